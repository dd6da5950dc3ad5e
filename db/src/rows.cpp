#include "rows.hpp"

namespace wecopt::db::rows {

const char* const study_counts_cte = R"SQL(
counts AS (
  SELECT study_id,
         SUM(state = 'queued')    AS queued,
         SUM(state = 'running')   AS running,
         SUM(state = 'succeeded') AS succeeded,
         SUM(state = 'failed')    AS failed,
         SUM(state = 'cancelled') AS cancelled,
         SUM(CASE WHEN state IN ('succeeded', 'failed', 'cancelled') THEN 1.0
                  WHEN state = 'running' THEN MIN(sim_time / end_time, 1.0)
                  ELSE 0.0 END) AS done
  FROM cases GROUP BY study_id
),
study_rows AS (
  SELECT s.id, s.name, s.kind, s.spec, s.created_at, s.cancelled_at, s.deleted_at, s.updated_at,
         s.driver_state, s.outcome,
         IFNULL(c.queued, 0) AS queued, IFNULL(c.running, 0) AS running,
         IFNULL(c.succeeded, 0) AS succeeded, IFNULL(c.failed, 0) AS failed,
         IFNULL(c.cancelled, 0) AS cancelled, IFNULL(c.done, 0) AS done,
         CASE WHEN s.deleted_at IS NOT NULL THEN 'deleted'
              WHEN IFNULL(c.running, 0) > 0 THEN 'running'
              WHEN IFNULL(c.queued, 0) > 0 THEN 'queued'
              WHEN s.driver_state = 'running' AND s.cancelled_at IS NULL THEN 'running'
              WHEN s.cancelled_at IS NOT NULL OR IFNULL(c.cancelled, 0) > 0 THEN 'cancelled'
              WHEN IFNULL(c.failed, 0) > 0 THEN 'failed'
              ELSE 'succeeded' END AS state
  FROM studies s LEFT JOIN counts c ON c.study_id = s.id
))SQL";

const char* const study_columns =
    "id, name, kind, spec, created_at, cancelled_at, deleted_at, updated_at, "
    "queued, running, succeeded, failed, cancelled, done, state, driver_state, outcome";

StudyRecord read_study(const Statement& s) {
  StudyRecord r;
  r.id = s.integer(0);
  r.name = s.text(1);
  r.kind = s.text(2);
  r.spec = nlohmann::json::parse(s.text(3));
  r.created_at = s.real(4);
  r.cancelled_at = s.optional_real(5);
  r.deleted_at = s.optional_real(6);
  r.updated_at = s.integer(7);
  r.counts.queued = static_cast<int>(s.integer(8));
  r.counts.running = static_cast<int>(s.integer(9));
  r.counts.succeeded = static_cast<int>(s.integer(10));
  r.counts.failed = static_cast<int>(s.integer(11));
  r.counts.cancelled = static_cast<int>(s.integer(12));
  const int total = r.counts.total();
  r.progress = total > 0 ? s.real(13) / total : 0.0;
  r.state = s.text(14);
  r.driver_state = s.optional_text(15);
  if (auto o = s.optional_text(16)) r.outcome = nlohmann::json::parse(*o);
  return r;
}

const char* const case_columns =
    "c.id, c.study_id, c.position, c.name, c.variables, c.case_hash, c.solver_version, c.state, "
    "c.sim_time, c.end_time, c.attempts, c.resumes, c.cached_from, c.error, c.queued_at, "
    "c.started_at, c.heartbeat_at, c.finished_at, c.wall_seconds, c.updated_at, c.job_id, "
    "c.job_state, c.job_reason";

CaseRecord read_case(const Statement& s) {
  CaseRecord r;
  r.id = s.integer(0);
  r.study_id = s.integer(1);
  r.position = static_cast<int>(s.integer(2));
  r.name = s.text(3);
  r.variables = nlohmann::json::parse(s.text(4));
  r.case_hash = s.text(5);
  r.solver_version = s.text(6);
  r.state = case_state_from_string(s.text(7)).value_or(CaseState::failed);
  r.sim_time = s.real(8);
  r.end_time = s.real(9);
  r.attempts = static_cast<int>(s.integer(10));
  r.resumes = static_cast<int>(s.integer(11));
  r.cached_from = s.optional_integer(12);
  r.error = s.optional_text(13);
  r.queued_at = s.real(14);
  r.started_at = s.optional_real(15);
  r.heartbeat_at = s.optional_real(16);
  r.finished_at = s.optional_real(17);
  r.wall_seconds = s.optional_real(18);
  r.updated_at = s.integer(19);
  r.job_id = s.optional_text(20);
  r.job_state = s.optional_text(21);
  r.job_reason = s.optional_text(22);
  return r;
}

}  // namespace wecopt::db::rows
