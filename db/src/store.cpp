// The store's plumbing: connections, the stamp clock and the result cache.
#include "wecopt/db/store.hpp"

#include <algorithm>
#include <chrono>

#include "wecopt/db/migrations.hpp"
#include "wecopt/db/sqlite.hpp"
#include "runner_lock.hpp"

namespace wecopt::db {

double unix_now() {
  using namespace std::chrono;
  return duration<double>(system_clock::now().time_since_epoch()).count();
}

Store::ReaderLease::ReaderLease(Store& s, std::unique_ptr<Connection> c)
    : store_(s), conn_(std::move(c)) {}
Store::ReaderLease::ReaderLease(ReaderLease&& o) noexcept
    : store_(o.store_), conn_(std::move(o.conn_)) {}
Store::ReaderLease::~ReaderLease() {
  if (!conn_) return;
  std::lock_guard lock(store_.readers_mutex_);
  store_.idle_readers_.push_back(std::move(conn_));
  store_.readers_cv_.notify_one();
}

Store::Store(const std::string& path, std::string solver_version, int readers)
    : solver_version_(std::move(solver_version)), path_(path) {
  writer_ = std::make_unique<Connection>(path);
  migrate(*writer_);
  for (int i = 0; i < std::max(1, readers); ++i) {
    auto c = std::make_unique<Connection>(path);
    c->exec("PRAGMA query_only = ON");
    idle_readers_.push_back(std::move(c));
  }
}

Store::~Store() = default;

Store::ReaderLease Store::reader() {
  std::unique_lock lock(readers_mutex_);
  readers_cv_.wait(lock, [&] { return !idle_readers_.empty(); });
  auto c = std::move(idle_readers_.back());
  idle_readers_.pop_back();
  return ReaderLease(*this, std::move(c));
}

std::int64_t Store::next_stamp() {
  // Microseconds since the epoch, but strictly greater than any stamp
  // given before, so two changes in one microsecond (or a clock stepped
  // back) never share a stamp and a poller never skips one.
  const auto now_us = static_cast<std::int64_t>(unix_now() * 1e6);
  Statement read(*writer_, "SELECT last_stamp FROM clock WHERE id = 1");
  read.step();
  const std::int64_t stamp = std::max(now_us, read.integer(0) + 1);
  Statement(*writer_, "UPDATE clock SET last_stamp = ? WHERE id = 1").bind(1, stamp).run();
  return stamp;
}

void Store::touch_study(std::int64_t study_id, std::int64_t stamp) {
  Statement(*writer_, "UPDATE studies SET updated_at = ? WHERE id = ?")
      .bind(1, stamp)
      .bind(2, study_id)
      .run();
}

void Store::touch_study_of_case(std::int64_t case_id, std::int64_t stamp) {
  Statement(*writer_, "UPDATE studies SET updated_at = ? WHERE id = (SELECT study_id FROM cases WHERE id = ?)")
      .bind(1, stamp)
      .bind(2, case_id)
      .run();
}

void Store::accept_solver_versions(std::vector<std::string> versions) {
  std::lock_guard lock(write_mutex_);
  accepted_solver_versions_ = std::move(versions);
}

namespace {

struct CachedCase {
  std::int64_t id;
  std::string solver_version;
};

// The succeeded case (other than `except`) that answers `hash`: computed
// by solver `own` if one was, else by one of `accepted`.
std::optional<CachedCase> cached_case(Connection& c, const std::string& hash, std::int64_t except, const std::string& own,
                                      const std::vector<std::string>& accepted) {
  std::string versions = "?2";
  for (std::size_t k = 0; k < accepted.size(); ++k) versions += ", ?" + std::to_string(k + 4);
  Statement find(c,
                 "SELECT id, solver_version FROM cases WHERE case_hash = ?1 AND solver_version IN (" + versions +
                     ") AND state = 'succeeded' AND id <> ?3 ORDER BY solver_version = ?2 DESC, id LIMIT 1");
  find.bind(1, hash).bind(2, own).bind(3, except);
  for (std::size_t k = 0; k < accepted.size(); ++k) find.bind(static_cast<int>(k + 4), accepted[k]);
  if (!find.step()) return std::nullopt;
  return CachedCase{find.integer(0), find.text(1)};
}

}  // namespace

std::optional<CaseRecord> Store::finished_case(const std::string& hash) {
  std::vector<std::string> accepted;
  {
    std::lock_guard lock(write_mutex_);
    accepted = accepted_solver_versions_;
  }
  std::optional<CachedCase> found;
  {
    auto lease = reader();
    found = cached_case(*lease, hash, 0, solver_version_, accepted);
  }
  if (!found) return std::nullopt;
  return case_by_id(found->id);
}

bool Store::answer_from_cache(std::int64_t case_id, const std::string& hash, std::int64_t stamp) {
  const auto found = cached_case(*writer_, hash, case_id, solver_version_, accepted_solver_versions_);
  if (!found) return false;
  const std::int64_t source = found->id;
  const std::string source_version = found->solver_version;
  const double now = unix_now();
  // The answer carries the version of the solver that computed it.
  Statement(*writer_,
            "UPDATE cases SET state = 'succeeded', cached_from = ?, sim_time = end_time, "
            "error = NULL, finished_at = ?, wall_seconds = 0, updated_at = ?, solver_version = ? "
            "WHERE id = ?")
      .bind(1, source)
      .bind(2, now)
      .bind(3, stamp)
      .bind(4, source_version)
      .bind(5, case_id)
      .run();
  Statement(*writer_,
            "INSERT OR REPLACE INTO results (case_id, name, value, se, periods) "
            "SELECT ?, name, value, se, periods FROM results WHERE case_id = ?")
      .bind(1, case_id)
      .bind(2, source)
      .run();
  Statement(*writer_,
            "INSERT OR REPLACE INTO artifacts (case_id, name, path, size, sha256) "
            "SELECT ?, name, path, size, sha256 FROM artifacts WHERE case_id = ?")
      .bind(1, case_id)
      .bind(2, source)
      .run();
  return true;
}

void Store::answer_duplicates(std::int64_t source_id, std::int64_t stamp) {
  std::vector<std::pair<std::int64_t, std::int64_t>> waiting;  // case, study
  {
    Statement s(*writer_,
                "SELECT q.id, q.study_id FROM cases q JOIN cases src ON src.id = ? "
                "WHERE q.state = 'queued' AND q.case_hash = src.case_hash "
                "AND q.solver_version = src.solver_version");
    s.bind(1, source_id);
    while (s.step()) waiting.emplace_back(s.integer(0), s.integer(1));
  }
  Statement hash(*writer_, "SELECT case_hash FROM cases WHERE id = ?");
  hash.bind(1, source_id);
  if (!hash.step()) return;
  const std::string h = hash.text(0);
  for (auto [case_id, study_id] : waiting) {
    answer_from_cache(case_id, h, stamp);
    touch_study(study_id, stamp);
  }
}

}  // namespace wecopt::db
