#include "wecopt/server/worker_pool.hpp"

#include <chrono>
#include <iostream>

#include "wecopt/db/store.hpp"
#include "wecopt/server/run_outcome.hpp"
#include "wecopt/solver/case.hpp"
#include "wecopt/solver/error.hpp"
#include "wecopt/solver/field_reader.hpp"
#include "wecopt/solver/run.hpp"

namespace wecopt::server {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

WorkerPool::WorkerPool(db::Store& store, PoolOptions options)
    : store_(store), options_(std::move(options)) {}

WorkerPool::~WorkerPool() { shutdown(); }

void WorkerPool::start() {
  fs::create_directories(options_.data_dir / "cases");
  for (int i = 0; i < options_.workers; ++i) threads_.emplace_back([this] { work_loop(); });
}

void WorkerPool::wake() {
  std::lock_guard lock(mutex_);
  ++wake_generation_;
  wake_cv_.notify_all();
}

void WorkerPool::cancel(const std::vector<std::int64_t>& case_ids) {
  std::lock_guard lock(mutex_);
  for (auto id : case_ids) {
    if (auto it = runs_.find(id); it != runs_.end()) {
      it->second->by_user = true;
      it->second->stop = true;
    } else {
      cancel_requested_.insert(id);
    }
  }
}

void WorkerPool::shutdown() {
  {
    std::lock_guard lock(mutex_);
    if (stopping_ && threads_.empty()) return;
    stopping_ = true;
    for (auto& [id, r] : runs_) r->stop = true;
    wake_cv_.notify_all();
  }
  for (auto& t : threads_) t.join();
  threads_.clear();
}

int WorkerPool::running() const {
  std::lock_guard lock(mutex_);
  return static_cast<int>(runs_.size());
}

std::shared_ptr<WorkerPool::Run> WorkerPool::register_run(std::int64_t case_id) {
  std::lock_guard lock(mutex_);
  auto r = std::make_shared<Run>();
  if (cancel_requested_.erase(case_id)) r->by_user = r->stop = true;
  if (stopping_) r->stop = true;
  runs_[case_id] = r;
  return r;
}

void WorkerPool::unregister_run(std::int64_t case_id) {
  std::lock_guard lock(mutex_);
  runs_.erase(case_id);
}

void WorkerPool::work_loop() {
  for (;;) {
    std::uint64_t seen;
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
      seen = wake_generation_;
    }
    std::optional<db::CaseRecord> next;
    try {
      next = store_.claim_next_case();
    } catch (const std::exception& e) {
      std::cerr << "wecopt serve: cannot claim a case: " << e.what() << "\n";
    }
    if (next) {
      run(*next);
      continue;
    }
    std::unique_lock lock(mutex_);
    // Polls as well as waits: a case can become runnable without a wake,
    // when the identical case it waited for fails.
    wake_cv_.wait_for(lock, std::chrono::seconds(1),
                      [&] { return stopping_ || wake_generation_ != seen; });
  }
}

void WorkerPool::run(const db::CaseRecord& c) {
  auto handle = register_run(c.id);
  try {
    run_and_record(c, *handle);
  } catch (const std::exception& e) {
    // The store itself failed; the case stays `running` and start-up
    // recovery queues it again.
    std::cerr << "wecopt serve: case " << c.id << ": cannot record its outcome: " << e.what()
              << "\n";
  }
  unregister_run(c.id);
  wake();  // duplicates of this case may be answerable, or runnable, now
}

void WorkerPool::run_and_record(const db::CaseRecord& c, Run& handle) {
  const fs::path dir = case_folder(options_.data_dir, c.id);
  try {
    prepare_case_folder(store_, options_.data_dir, c.id);
    const Case spec = parse_case(c.case_json);
    RunOptions o;
    o.out_dir = dir.string();
    o.threads = options_.threads_per_case;
    o.cancel = &handle.stop;
    o.checkpoint_interval = options_.checkpoint_interval;
    o.resume = true;
    auto last_write = Clock::now() - std::chrono::hours(1);
    o.on_progress = [&](const Progress& p) {
      const auto now = Clock::now();
      if (std::chrono::duration<double>(now - last_write).count() < options_.progress_write_interval)
        return;
      last_write = now;
      store_.record_progress(c.id, p.time);
    };
    const auto t0 = Clock::now();
    const nlohmann::json summary = run_case(spec, o);
    record_success(store_, options_.data_dir, c.id, summary,
                   std::chrono::duration<double>(Clock::now() - t0).count());
  } catch (const Cancelled&) {
    if (handle.by_user) store_.mark_cancelled(c.id);
    else store_.requeue_interrupted(c.id);
  } catch (const CaseError& e) {
    record_failure(store_, c.id, RunFailure::invalid_case, format_errors(e.errors()),
                   options_.max_attempts);
  } catch (const SimulationError& e) {
    record_failure(store_, c.id, RunFailure::permanent, e.what(), options_.max_attempts);
  } catch (const std::exception& e) {
    // Anything else (a full disk, an unreadable checkpoint) may pass.
    record_failure(store_, c.id, RunFailure::transient, e.what(), options_.max_attempts);
  }
}

}  // namespace wecopt::server
