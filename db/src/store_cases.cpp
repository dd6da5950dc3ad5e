// Cases: reads, and the state changes a worker makes while running them.
#include <sstream>

#include "rows.hpp"
#include "runner_lock.hpp"
#include "wecopt/db/sqlite.hpp"
#include "wecopt/db/store.hpp"

namespace wecopt::db {
namespace {

void attach_results(Connection& c, std::vector<CaseRecord>& cases) {
  if (cases.empty()) return;
  std::map<std::int64_t, CaseRecord*> by_id;
  std::ostringstream ids;
  for (auto& r : cases) {
    ids << (by_id.empty() ? "" : ",") << r.id;
    by_id[r.id] = &r;
  }
  // The ids come from the database itself, never from a request.
  Statement s(c, "SELECT case_id, name, value, se, periods FROM results WHERE case_id IN (" + ids.str() + ")");
  while (s.step()) {
    auto& results = by_id.at(s.integer(0))->results;
    const std::string name = s.text(1);
    results[name] = s.real(2);
    if (auto se = s.optional_real(3)) results[name + standard_error_suffix] = *se;
    if (auto n = s.optional_integer(4)) results[name + periods_suffix] = static_cast<double>(*n);
  }
}

// A "<figure>_se" or "<figure>_periods" whose figure is among the results:
// stored in that figure's row, not as a row of its own.
bool is_companion(const std::map<std::string, double>& results, const std::string& name) {
  for (const std::string suffix : {standard_error_suffix, periods_suffix})
    if (name.size() > suffix.size() && name.ends_with(suffix) &&
        results.contains(name.substr(0, name.size() - suffix.size())))
      return true;
  return false;
}

std::optional<double> companion(const std::map<std::string, double>& results, const std::string& name) {
  auto it = results.find(name);
  return it == results.end() ? std::nullopt : std::optional<double>(it->second);
}

}  // namespace

std::optional<CaseRecord> Store::case_by_id(std::int64_t id) {
  auto lease = reader();
  Connection& c = *lease;
  Transaction t(c, Transaction::Mode::read);
  Statement s(c, std::string("SELECT ") + rows::case_columns +
                     ", c.case_json, st.deleted_at IS NOT NULL FROM cases c "
                     "JOIN studies st ON st.id = c.study_id WHERE c.id = ?");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  std::vector<CaseRecord> one{rows::read_case(s)};
  one[0].case_json = nlohmann::json::parse(s.text(rows::case_column_count));
  one[0].study_deleted = s.integer(rows::case_column_count + 1) != 0;
  attach_results(c, one);
  Statement a(c, "SELECT name, path, size, sha256 FROM artifacts WHERE case_id = ? ORDER BY name");
  a.bind(1, id);
  while (a.step()) one[0].artifacts.push_back({a.text(0), a.text(1), a.integer(2), a.text(3)});
  return std::move(one[0]);
}

CasePage Store::list_cases(std::int64_t study_id, const CaseQuery& q) {
  auto lease = reader();
  Connection& c = *lease;
  Transaction t(c, Transaction::Mode::read);
  std::string where = " WHERE c.study_id = ?1";
  if (q.updated_after) where += " AND c.updated_at > ?2";
  if (q.state) where += " AND c.state = ?3";
  auto bind = [&](Statement& s) {
    s.bind(1, study_id);
    if (q.updated_after) s.bind(2, *q.updated_after);
    if (q.state) s.bind(3, std::string(to_string(*q.state)));
  };
  CasePage page;
  {
    Statement s(c, std::string("SELECT ") + rows::case_columns + " FROM cases c" + where +
                       " ORDER BY c.position LIMIT ?4 OFFSET ?5");
    bind(s);
    s.bind(4, q.page.limit).bind(5, q.page.offset);
    while (s.step()) page.cases.push_back(rows::read_case(s));
  }
  {
    Statement s(c, "SELECT COUNT(*) FROM cases c" + where);
    bind(s);
    s.step();
    page.total = s.integer(0);
  }
  attach_results(c, page.cases);
  Statement clock(c, "SELECT last_stamp FROM clock WHERE id = 1");
  clock.step();
  page.cursor = clock.integer(0);
  return page;
}

StateCounts Store::case_counts() {
  auto lease = reader();
  Statement s(*lease, "SELECT state, COUNT(*) FROM cases GROUP BY state");
  StateCounts n;
  while (s.step()) {
    const int k = static_cast<int>(s.integer(1));
    switch (case_state_from_string(s.text(0)).value_or(CaseState::failed)) {
      case CaseState::queued: n.queued = k; break;
      case CaseState::running: n.running = k; break;
      case CaseState::succeeded: n.succeeded = k; break;
      case CaseState::failed: n.failed = k; break;
      case CaseState::cancelled: n.cancelled = k; break;
    }
  }
  return n;
}

std::optional<CaseRecord> Store::claim_next_case() {
  std::lock_guard lock(write_mutex_);
  Transaction t(*writer_, Transaction::Mode::write);
  const std::int64_t stamp = next_stamp();
  for (;;) {
    // A case identical to a running one waits: it is answered from that
    // run's result when it finishes, instead of being simulated twice.
    Statement next(*writer_,
                   std::string("SELECT ") + rows::case_columns + ", c.case_json FROM cases c "
                   "JOIN studies st ON st.id = c.study_id "
                   "WHERE c.state = 'queued' AND st.deleted_at IS NULL "
                   "AND NOT EXISTS (SELECT 1 FROM cases r WHERE r.state = 'running' "
                   "  AND r.case_hash = c.case_hash AND r.solver_version = ?1) "
                   "ORDER BY c.id LIMIT 1");
    next.bind(1, solver_version_);
    if (!next.step()) {
      t.commit();  // cache answers given on the way are kept
      return std::nullopt;
    }
    CaseRecord r = rows::read_case(next);
    r.case_json = nlohmann::json::parse(next.text(rows::case_column_count));
    if (answer_from_cache(r.id, r.case_hash, stamp)) {
      touch_study(r.study_id, stamp);
      continue;
    }
    const double now = unix_now();
    Statement(*writer_,
              "UPDATE cases SET state = 'running', attempts = attempts + 1, solver_version = ?, "
              "started_at = ?, heartbeat_at = ?, finished_at = NULL, updated_at = ?, "
              "job_id = NULL, job_state = NULL, job_reason = NULL WHERE id = ?")
        .bind(1, solver_version_)
        .bind(2, now)
        .bind(3, now)
        .bind(4, stamp)
        .bind(5, r.id)
        .run();
    touch_study(r.study_id, stamp);
    t.commit();
    r.state = CaseState::running;
    r.attempts += 1;
    r.solver_version = solver_version_;
    r.started_at = r.heartbeat_at = now;
    r.updated_at = stamp;
    r.job_id = r.job_state = r.job_reason = std::nullopt;
    return r;
  }
}

void Store::record_progress(std::int64_t case_id, double sim_time) {
  std::lock_guard lock(write_mutex_);
  Transaction t(*writer_, Transaction::Mode::write);
  const std::int64_t stamp = next_stamp();
  Statement(*writer_,
            "UPDATE cases SET sim_time = ?, heartbeat_at = ?, updated_at = ? "
            "WHERE id = ? AND state = 'running'")
      .bind(1, sim_time)
      .bind(2, unix_now())
      .bind(3, stamp)
      .bind(4, case_id)
      .run();
  touch_study_of_case(case_id, stamp);
  t.commit();
}

void Store::note_resume(std::int64_t case_id) {
  std::lock_guard lock(write_mutex_);
  Transaction t(*writer_, Transaction::Mode::write);
  Statement(*writer_, "UPDATE cases SET resumes = resumes + 1, updated_at = ? WHERE id = ?")
      .bind(1, next_stamp())
      .bind(2, case_id)
      .run();
  t.commit();
}

namespace {

// Moves a case to `state`, stamps it and its study, in the caller's transaction.
void set_state(Connection& w, std::int64_t case_id, const char* state, std::int64_t stamp,
               const std::string& extra_set = "") {
  Statement(w, std::string("UPDATE cases SET state = ?, updated_at = ?") + extra_set +
                   " WHERE id = ?")
      .bind(1, state)
      .bind(2, stamp)
      .bind(3, case_id)
      .run();
  Statement(w,
            "UPDATE studies SET updated_at = ? WHERE id = (SELECT study_id FROM cases WHERE id = ?)")
      .bind(1, stamp)
      .bind(2, case_id)
      .run();
}

std::string finished_now() {
  std::ostringstream s;
  s.precision(17);
  s << ", finished_at = " << unix_now();
  return s.str();
}

}  // namespace

void Store::finish_case(std::int64_t case_id, const CaseOutcome& outcome) {
  std::lock_guard lock(write_mutex_);
  Transaction t(*writer_, Transaction::Mode::write);
  const std::int64_t stamp = next_stamp();
  std::ostringstream wall;
  wall.precision(17);
  wall << ", wall_seconds = " << outcome.wall_seconds;
  set_state(*writer_, case_id, "succeeded", stamp,
            ", sim_time = end_time, error = NULL" + finished_now() + wall.str());
  Statement(*writer_, "DELETE FROM results WHERE case_id = ?").bind(1, case_id).run();
  Statement(*writer_, "DELETE FROM artifacts WHERE case_id = ?").bind(1, case_id).run();
  for (const auto& [name, value] : outcome.results) {
    if (is_companion(outcome.results, name)) continue;
    const auto periods = companion(outcome.results, name + periods_suffix);
    Statement(*writer_, "INSERT INTO results (case_id, name, value, se, periods) VALUES (?, ?, ?, ?, ?)")
        .bind(1, case_id)
        .bind(2, name)
        .bind(3, value)
        .bind(4, companion(outcome.results, name + standard_error_suffix))
        .bind(5, periods ? std::optional<std::int64_t>(static_cast<std::int64_t>(*periods)) : std::nullopt)
        .run();
  }
  for (const Artifact& a : outcome.artifacts)
    Statement(*writer_,
              "INSERT INTO artifacts (case_id, name, path, size, sha256) VALUES (?, ?, ?, ?, ?)")
        .bind(1, case_id)
        .bind(2, a.name)
        .bind(3, a.path)
        .bind(4, a.size)
        .bind(5, a.sha256)
        .run();
  answer_duplicates(case_id, stamp);
  t.commit();
}

CaseState Store::fail_attempt(std::int64_t case_id, const std::string& error, bool retryable,
                              int max_attempts) {
  std::lock_guard lock(write_mutex_);
  Transaction t(*writer_, Transaction::Mode::write);
  Statement s(*writer_, "SELECT attempts FROM cases WHERE id = ?");
  s.bind(1, case_id);
  if (!s.step()) return CaseState::failed;
  const bool retry = retryable && s.integer(0) < max_attempts;
  const std::int64_t stamp = next_stamp();
  set_state(*writer_, case_id, retry ? "queued" : "failed", stamp,
            retry ? std::string() : finished_now());
  Statement(*writer_, "UPDATE cases SET error = ? WHERE id = ?")
      .bind(1, error)
      .bind(2, case_id)
      .run();
  t.commit();
  return retry ? CaseState::queued : CaseState::failed;
}

void Store::mark_cancelled(std::int64_t case_id) {
  std::lock_guard lock(write_mutex_);
  Transaction t(*writer_, Transaction::Mode::write);
  set_state(*writer_, case_id, "cancelled", next_stamp(), finished_now());
  t.commit();
}

void Store::requeue_interrupted(std::int64_t case_id) {
  std::lock_guard lock(write_mutex_);
  Transaction t(*writer_, Transaction::Mode::write);
  set_state(*writer_, case_id, "queued", next_stamp(), ", attempts = MAX(attempts - 1, 0)");
  t.commit();
}

Recovery Store::recover_interrupted(int max_attempts, bool keep_jobs) {
  std::lock_guard lock(write_mutex_);
  if (!runner_lock_) runner_lock_ = std::make_unique<RunnerLock>(path_);
  Transaction t(*writer_, Transaction::Mode::write);
  const std::int64_t stamp = next_stamp();
  struct Left {
    std::int64_t id;
    int attempts;
    bool cancelled;
  };
  std::vector<Left> left;
  {
    Statement s(*writer_,
                "SELECT c.id, c.attempts, st.cancelled_at IS NOT NULL FROM cases c "
                "JOIN studies st ON st.id = c.study_id WHERE c.state = 'running'" +
                    std::string(keep_jobs ? " AND c.job_id IS NULL" : ""));
    while (s.step())
      left.push_back({s.integer(0), static_cast<int>(s.integer(1)), s.integer(2) != 0});
  }
  Recovery r;
  for (const Left& c : left) {
    if (c.cancelled) {
      set_state(*writer_, c.id, "cancelled", stamp, finished_now());
      ++r.cancelled;
    } else if (c.attempts >= max_attempts) {
      set_state(*writer_, c.id, "failed", stamp, finished_now());
      Statement(*writer_, "UPDATE cases SET error = ? WHERE id = ?")
          .bind(1, "the server stopped while this case ran, in each of its " +
                       std::to_string(c.attempts) + " attempts (retry budget " +
                       std::to_string(max_attempts) + ")")
          .bind(2, c.id)
          .run();
      ++r.failed;
    } else {
      set_state(*writer_, c.id, "queued", stamp);
      ++r.requeued;
    }
  }
  t.commit();
  return r;
}

void Store::record_job(std::int64_t case_id, const std::string& job_id, const std::string& state,
                       const std::string& reason) {
  std::lock_guard lock(write_mutex_);
  Transaction t(*writer_, Transaction::Mode::write);
  const std::int64_t stamp = next_stamp();
  Statement(*writer_,
            "UPDATE cases SET job_id = ?, job_state = ?, job_reason = ?, heartbeat_at = ?, "
            "updated_at = ? WHERE id = ?")
      .bind(1, job_id)
      .bind(2, state)
      .bind(3, reason)
      .bind(4, unix_now())
      .bind(5, stamp)
      .bind(6, case_id)
      .run();
  touch_study_of_case(case_id, stamp);
  t.commit();
}

void Store::record_job_state(std::int64_t case_id, const std::string& state,
                             const std::string& reason) {
  std::lock_guard lock(write_mutex_);
  Transaction t(*writer_, Transaction::Mode::write);
  Statement same(*writer_,
                 "SELECT 1 FROM cases WHERE id = ? AND job_state IS ? AND job_reason IS ?");
  same.bind(1, case_id).bind(2, state).bind(3, reason);
  if (same.step()) return;
  const std::int64_t stamp = next_stamp();
  Statement(*writer_, "UPDATE cases SET job_state = ?, job_reason = ?, updated_at = ? WHERE id = ?")
      .bind(1, state)
      .bind(2, reason)
      .bind(3, stamp)
      .bind(4, case_id)
      .run();
  touch_study_of_case(case_id, stamp);
  t.commit();
}

std::vector<CaseRecord> Store::running_jobs() {
  auto lease = reader();
  Statement s(*lease, std::string("SELECT ") + rows::case_columns +
                          " FROM cases c WHERE c.state = 'running' AND c.job_id IS NOT NULL "
                          "ORDER BY c.id");
  std::vector<CaseRecord> out;
  while (s.step()) out.push_back(rows::read_case(s));
  return out;
}

}  // namespace wecopt::db
