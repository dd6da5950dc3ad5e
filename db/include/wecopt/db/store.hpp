#pragma once
// The study store: every read and write of studies, cases, results and
// artifacts. One writer connection behind a mutex (SQLite allows one writer
// at a time anyway) and a few reader connections, which WAL lets run while
// the writer writes. Every state change is one transaction.
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "wecopt/db/records.hpp"

namespace wecopt::db {

class Connection;

// An Idempotency-Key reused for a different request body.
class IdempotencyConflict : public std::runtime_error {
 public:
  IdempotencyConflict(std::int64_t study_id)
      : std::runtime_error("this Idempotency-Key was used for a different study (id " +
                           std::to_string(study_id) + ")"),
        study_id(study_id) {}
  std::int64_t study_id;
};

// A study export that cannot be imported; what() names the field (a JSON
// pointer into the document) and what it must be.
class ImportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A second process asked to run the cases of a store another one runs.
class StoreBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RunnerLock;

class Store {
 public:
  // Opens or creates the database and applies pending migrations.
  // `solver_version` is the second half of every cache key.
  Store(const std::string& path, std::string solver_version, int readers = 4);
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  const std::string& solver_version() const { return solver_version_; }
  // Finished cases of these solver versions answer the cache too (as well
  // as this one's, which is preferred); the answered case records the
  // version that ran it. For results imported from an older build.
  void accept_solver_versions(std::vector<std::string> versions);

  // Studies. A submitted case whose hash and solver version match a
  // succeeded case is stored as succeeded at once, with its results.
  SubmitResult create_study(const NewStudy& study);
  std::vector<std::int64_t> add_cases(std::int64_t study_id, const std::vector<NewCase>& cases);
  std::optional<StudyRecord> study(std::int64_t id);
  StudyPage list_studies(const StudyQuery& q);
  // Marks the study cancelled and its queued cases cancelled; returns the
  // running cases, which stop when their runs see the cancel flag. A study
  // that has finished is left as it is (already_finished).
  CancelResult cancel_study(std::int64_t id);
  // Hides the study (and cancels it); files stay, since other studies'
  // cached cases may point at them.
  DeleteResult delete_study(std::int64_t id);

  // Studies the study engine drives. Saving the outcome stamps the study;
  // a cancelled study's driver_state turns 'cancelled' with the driver's
  // final save, not with the cancel itself.
  void save_study_outcome(std::int64_t id, const nlohmann::json& outcome,
                          const std::string& driver_state);
  // Driven studies whose driver has not finished, cancelled ones included:
  // to resume, or to close, at start-up.
  std::vector<std::int64_t> unfinished_driven_studies();
  // A study cancelled while no engine drove it: its stored outcome stays,
  // its driver_state says 'cancelled'.
  void close_cancelled_study(std::int64_t id);

  // A study that travels (study_export.cpp, study_import.cpp): its spec,
  // driver state and outcome, and every case with its canonical JSON,
  // hash, solver version, state, results (every column of the results
  // table) and artifacts' metadata, as one JSON document in a fixed order.
  // nullopt for a study that is not there or deleted.
  std::optional<nlohmann::json> export_study(std::int64_t id);
  // Loads an export, in one transaction: a study the store holds already
  // (by its key) is merged case by case, so importing twice adds nothing.
  // Throws ImportError for a document it cannot take, changing nothing.
  ImportSummary import_study(const nlohmann::json& doc);

  // Cases.
  std::optional<CaseRecord> case_by_id(std::int64_t id);
  // The case of any study that computed this hash and succeeded, under this
  // solver version (preferred) or an accepted one: what the cache would
  // answer with, read without claiming or writing anything.
  std::optional<CaseRecord> finished_case(const std::string& hash);
  CasePage list_cases(std::int64_t study_id, const CaseQuery& q);
  StateCounts case_counts();

  // The worker's side. claim_next_case answers queued cases from the
  // cache where it can, skips cases identical to one already running, and
  // returns the next one to run, marked running with one more attempt.
  std::optional<CaseRecord> claim_next_case();
  void record_progress(std::int64_t case_id, double sim_time);
  void note_resume(std::int64_t case_id);
  // Stores the outcome and answers queued duplicates from it.
  void finish_case(std::int64_t case_id, const CaseOutcome& outcome);
  // Back to queued while attempts remain and the error is worth a retry,
  // else failed; the error is kept either way. Returns the new state.
  CaseState fail_attempt(std::int64_t case_id, const std::string& error, bool retryable,
                         int max_attempts);
  void mark_cancelled(std::int64_t case_id);
  // A run stopped by shutdown: queued again, the attempt not counted.
  void requeue_interrupted(std::int64_t case_id);
  // At start-up: this process becomes the store's one runner (StoreBusy
  // if another live process is; reading, exporting and importing need no
  // such lock). Then cases left `running` by a server that died are queued
  // again (their runs resume from checkpoints), or failed once they used
  // up `max_attempts`, or cancelled when their study was. With
  // `keep_jobs`, running cases that carry a job id are left alone: their
  // jobs live on in the cluster, and the executor watches them again.
  Recovery recover_interrupted(int max_attempts, bool keep_jobs = false);

  // A cluster executor's side. The job a claimed case was submitted as,
  // and what the scheduler later says of it (state and reason as it gives
  // them); a write that changes nothing stamps nothing.
  void record_job(std::int64_t case_id, const std::string& job_id, const std::string& state,
                  const std::string& reason);
  void record_job_state(std::int64_t case_id, const std::string& state, const std::string& reason);
  // Running cases that carry a job id: the jobs to watch after a restart.
  std::vector<CaseRecord> running_jobs();

 private:
  // A reader connection borrowed from the pool for one read.
  class ReaderLease {
   public:
    ReaderLease(Store& s, std::unique_ptr<Connection> c);
    ReaderLease(ReaderLease&& o) noexcept;
    ~ReaderLease();
    Connection& operator*() { return *conn_; }

   private:
    Store& store_;
    std::unique_ptr<Connection> conn_;
  };
  ReaderLease reader();
  std::int64_t next_stamp();  // inside a write transaction
  void touch_study(std::int64_t study_id, std::int64_t stamp);
  void touch_study_of_case(std::int64_t case_id, std::int64_t stamp);
  std::vector<std::int64_t> cancel_in_transaction(std::int64_t study_id, std::int64_t stamp);
  std::int64_t insert_case(std::int64_t study_id, int position, const NewCase& c,
                           double now, std::int64_t stamp);
  bool answer_from_cache(std::int64_t case_id, const std::string& hash, std::int64_t stamp);
  void answer_duplicates(std::int64_t source_id, std::int64_t stamp);

  // An exported case's result (at JSON pointer `at`) written into row `case_id`.
  void import_outcome(std::int64_t case_id, const nlohmann::json& exported, const std::string& at,
                      const std::string& artifact_prefix, ImportSummary& summary);

  std::string solver_version_;
  std::vector<std::string> accepted_solver_versions_;  // under write_mutex_
  std::mutex write_mutex_;
  std::unique_ptr<Connection> writer_;
  std::mutex readers_mutex_;
  std::condition_variable readers_cv_;
  std::vector<std::unique_ptr<Connection>> idle_readers_;
  std::string path_;
  std::unique_ptr<RunnerLock> runner_lock_;  // held from recover_interrupted on
};

double unix_now();

}  // namespace wecopt::db
