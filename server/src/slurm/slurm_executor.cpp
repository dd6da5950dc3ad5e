#include "wecopt/server/slurm_executor.hpp"

#include <chrono>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "job_script.hpp"
#include "job_verdict.hpp"
#include "scheduler.hpp"
#include "wecopt/db/store.hpp"
#include "wecopt/server/run_outcome.hpp"

namespace wecopt::server {

namespace fs = std::filesystem;

namespace {

std::string wecopt_for_nodes(const SlurmSettings& s) {
  if (!s.wecopt_binary.empty()) return s.wecopt_binary;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && self.filename() == "wecopt") return self.string();
  throw std::invalid_argument(
      "--slurm-wecopt must name the wecopt binary the compute nodes run (this program is " +
      (ec ? std::string("unknown") : self.string()) + ")");
}

std::optional<int> read_exit_status(const fs::path& dir) {
  std::ifstream in(dir / slurm::exit_status_file);
  int status = 0;
  if (in >> status) return status;
  return std::nullopt;
}

// The last words of the job's log: what sim said when it stopped. Lines
// from "wecopt sim:" on when there are such, else the last few.
std::string log_tail(const fs::path& dir) {
  std::ifstream in(dir / slurm::log_file, std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff keep = std::min<std::streamoff>(size, 4000);
  in.seekg(size - keep);
  std::string text(static_cast<std::size_t>(keep), '\0');
  in.read(text.data(), keep);
  for (char& ch : text)
    if (ch == '\r') ch = '\n';
  std::string tail;
  if (const auto at = text.rfind("wecopt sim:"); at != std::string::npos) {
    tail = text.substr(at + 12);
    // sim's pointer to the partial results names the folder the case already has.
    tail = tail.substr(0, tail.find("\nresults up to that point"));
  } else {
    std::size_t start = text.size();
    for (int lines = 0; lines < 4 && start > 0; ++lines) {
      start = text.rfind('\n', start - 1);
      if (start == std::string::npos) {
        start = 0;
        break;
      }
    }
    tail = text.substr(start);
  }
  std::string flat;
  for (char ch : tail) {
    if (ch == '\n') {
      if (!flat.empty() && flat.back() != ' ') flat += ' ';
    } else {
      flat += ch;
    }
  }
  while (!flat.empty() && flat.back() == ' ') flat.pop_back();
  while (!flat.empty() && flat.front() == ' ') flat.erase(0, 1);
  return flat;
}

std::optional<double> read_progress_time(const fs::path& dir) {
  std::ifstream in(dir / slurm::progress_file);
  if (!in) return std::nullopt;
  const auto j = nlohmann::json::parse(in, nullptr, false);
  if (!j.is_object() || !j.contains("time") || !j["time"].is_number()) return std::nullopt;
  return j["time"].get<double>();
}

}  // namespace

SlurmExecutor::SlurmExecutor(db::Store& store, SlurmSettings settings, fs::path data_dir,
                             double checkpoint_interval, int max_attempts)
    : store_(store),
      settings_(std::move(settings)),
      data_dir_(std::move(data_dir)),
      checkpoint_interval_(checkpoint_interval),
      max_attempts_(max_attempts) {
  settings_.wecopt_binary = wecopt_for_nodes(settings_);
}

SlurmExecutor::~SlurmExecutor() { shutdown(); }

void SlurmExecutor::start() {
  fs::create_directories(data_dir_ / "cases");
  // Jobs submitted before a restart are still the cluster's: follow them.
  for (const db::CaseRecord& c : store_.running_jobs()) {
    Job j;
    j.id = *c.job_id;
    j.state = c.job_state.value_or("");
    j.reason = c.job_reason.value_or("");
    j.progress_time = c.sim_time;
    std::lock_guard lock(mutex_);
    jobs_[c.id] = j;
  }
  thread_ = std::thread([this] { loop(); });
}

void SlurmExecutor::wake() {
  std::lock_guard lock(mutex_);
  woken_ = true;
  wake_cv_.notify_all();
}

void SlurmExecutor::cancel(const std::vector<std::int64_t>& case_ids) {
  std::vector<std::string> ids;
  {
    std::lock_guard lock(mutex_);
    for (auto id : case_ids) {
      if (auto it = jobs_.find(id); it != jobs_.end()) {
        it->second.cancel_requested = true;
        ids.push_back(it->second.id);
      } else {
        cancel_requested_.insert(id);
      }
    }
  }
  try {
    slurm::cancel_jobs(ids);
  } catch (const std::exception& e) {
    std::cerr << "wecopt serve: cannot cancel Slurm jobs: " << e.what() << "\n";
  }
  wake();  // the loop sees the cancelled jobs end sooner
}

void SlurmExecutor::shutdown() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    wake_cv_.notify_all();
  }
  if (thread_.joinable()) thread_.join();
}

int SlurmExecutor::running() const {
  std::lock_guard lock(mutex_);
  int n = 0;
  for (const auto& [id, j] : jobs_) n += j.state == "RUNNING";
  return n;
}

void SlurmExecutor::loop() {
  using Clock = std::chrono::steady_clock;
  for (;;) {
    try {
      follow_jobs();
      submit_queued();
    } catch (const std::exception& e) {
      // The controller or the store is out of reach for now; try again later.
      std::cerr << "wecopt serve: slurm executor: " << e.what() << "\n";
    }
    std::unique_lock lock(mutex_);
    if (stopping_) return;
    const double backoff = std::min(30.0, 2.0 * submit_failures_);
    const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(
                                              std::max(settings_.poll_interval, backoff)));
    wake_cv_.wait_until(lock, until, [&] { return stopping_ || (woken_ && submit_failures_ == 0); });
    woken_ = false;
    if (stopping_) return;
  }
}

void SlurmExecutor::submit_queued() {
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      if (stopping_ || static_cast<int>(jobs_.size()) >= settings_.max_jobs) return;
    }
    std::optional<db::CaseRecord> next = store_.claim_next_case();
    if (!next) return;
    if (!submit(*next)) return;  // sbatch failed: back off before the next
  }
}

bool SlurmExecutor::submit(const db::CaseRecord& c) {
  {
    std::lock_guard lock(mutex_);
    if (cancel_requested_.erase(c.id)) {
      store_.mark_cancelled(c.id);
      return true;
    }
  }
  const fs::path dir = case_folder(data_dir_, c.id);
  try {
    prepare_case_folder(store_, data_dir_, c.id);
    std::error_code ec;
    fs::remove(dir / slurm::exit_status_file, ec);  // an earlier attempt's
    fs::remove(dir / slurm::progress_file, ec);
    std::ofstream(dir / slurm::case_file) << c.case_json.dump(2) << "\n";
    std::ofstream(dir / slurm::script_file)
        << slurm::job_script(dir, settings_.wecopt_binary, settings_.cpus_per_case,
                             checkpoint_interval_);
    const std::string id = slurm::submit_batch_job(slurm::sbatch_options(c.id, dir, settings_),
                                                   dir / slurm::script_file);
    store_.record_job(c.id, id, "PENDING", "submitted");
    Job j;
    j.id = id;
    j.state = "PENDING";
    j.reason = "submitted";
    bool cancel_now = false;
    {
      std::lock_guard lock(mutex_);
      // A cancel that came while sbatch ran found no job to stop yet.
      cancel_now = j.cancel_requested = cancel_requested_.erase(c.id) > 0;
      jobs_[c.id] = j;
      submit_failures_ = 0;
    }
    if (cancel_now) cancel({c.id});
    return true;
  } catch (const slurm::SchedulerError& e) {
    // A bad partition or account fails every time: the attempts run out
    // and the case fails with sbatch's words.
    ++submit_failures_;
    record_failure(store_, c.id, RunFailure::transient, e.what(), max_attempts_);
    return false;
  } catch (const std::exception& e) {
    ++submit_failures_;
    record_failure(store_, c.id, RunFailure::transient,
                   "cannot prepare the case folder " + dir.string() + ": " + e.what(),
                   max_attempts_);
    return false;
  }
}

void SlurmExecutor::follow_jobs() {
  std::vector<std::string> ids;
  std::map<std::string, std::int64_t> case_of;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [case_id, j] : jobs_) {
      ids.push_back(j.id);
      case_of[j.id] = case_id;
    }
  }
  if (ids.empty()) return;
  const auto states = slurm::job_states(ids);  // throws when Slurm is unreachable
  for (const auto& [job_id, case_id] : case_of) {
    Job job;
    {
      std::lock_guard lock(mutex_);
      job = jobs_.at(case_id);
    }
    const fs::path dir = case_folder(data_dir_, case_id);
    const auto exit_status = read_exit_status(dir);
    const auto it = states.find(job_id);
    const slurm::JobVerdict v =
        it == states.end()
            ? slurm::judge_forgotten_job(job_id, exit_status, log_tail(dir), job.cancel_requested)
            : slurm::judge_job(job_id, it->second, exit_status,
                               exit_status != 0 ? log_tail(dir) : "",
                               job.cancel_requested);
    if (it != states.end() && (it->second.state != job.state || it->second.reason != job.reason)) {
      // Requeued by Slurm (preemption, a node failure): the next run picks
      // up the checkpoint the last one left.
      if (job.state == "RUNNING" && v.fate == slurm::JobFate::waiting &&
          fs::exists(dir / "checkpoint.bin"))
        store_.note_resume(case_id);
      store_.record_job_state(case_id, it->second.state, it->second.reason);
      job.state = it->second.state;
      job.reason = it->second.reason;
    }
    if (v.fate == slurm::JobFate::running) {
      if (const auto t = read_progress_time(dir); t && *t != job.progress_time) {
        store_.record_progress(case_id, *t);
        job.progress_time = *t;
      }
    }
    const bool ended = conclude(case_id, job, v);
    std::lock_guard lock(mutex_);
    if (ended) {
      jobs_.erase(case_id);
    } else {
      job.cancel_requested = jobs_.at(case_id).cancel_requested;  // a cancel that came meanwhile
      jobs_[case_id] = job;
    }
  }
}

bool SlurmExecutor::conclude(std::int64_t case_id, const Job& job, const slurm::JobVerdict& v) {
  switch (v.fate) {
    case slurm::JobFate::waiting:
    case slurm::JobFate::running:
      return false;
    case slurm::JobFate::succeeded: {
      const fs::path dir = case_folder(data_dir_, case_id);
      std::ifstream in(dir / "summary.json");
      const auto summary = nlohmann::json::parse(in, nullptr, false);
      if (!summary.is_object()) {
        record_failure(store_, case_id, RunFailure::transient,
                       "Slurm job " + job.id + " ended, but " + (dir / "summary.json").string() +
                           " is missing or unreadable (is the data folder shared with the nodes?)",
                       max_attempts_);
        return true;
      }
      record_success(store_, data_dir_, case_id, summary, summary.value("wall_seconds", 0.0));
      return true;
    }
    case slurm::JobFate::failed:
      record_failure(store_, case_id, v.failure, v.message, max_attempts_);
      return true;
    case slurm::JobFate::cancelled:
      store_.record_job_state(case_id, job.state.empty() ? "CANCELLED" : job.state, v.message);
      store_.mark_cancelled(case_id);
      return true;
    case slurm::JobFate::requeue:
      store_.requeue_interrupted(case_id);
      return true;
  }
  return false;
}

}  // namespace wecopt::server
