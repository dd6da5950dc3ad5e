#pragma once
// The schema as numbered migrations. A database records the last one
// applied in PRAGMA user_version; opening it applies the rest, each in its
// own transaction, so an interrupted upgrade leaves a consistent version.
#include <string>
#include <vector>

namespace wecopt::db {

class Connection;

struct Migration {
  int version;              // 1, 2, ...: consecutive, never reused
  std::string description;
  std::string sql;
};

const std::vector<Migration>& migrations();
int latest_schema_version();
int schema_version(Connection& c);
// Applies every migration above the database's version, up to `target`
// (default: the latest). Throws DatabaseError when the database is newer
// than this build knows.
void migrate(Connection& c, int target = -1);

}  // namespace wecopt::db
