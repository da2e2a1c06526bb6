#pragma once
// The schema's migration steps, parsed from db/schema.sql (embedded at build time).
#include <string>
#include <string_view>
#include <vector>

namespace c2f::db {

/// One step: running `sql` on a database at `version - 1` brings it to `version`.
struct Migration {
  int version = 0;
  std::string sql;
};

/// Splits an SQL text into the blocks introduced by lines `-- @migration N`. Text before the
/// first marker is a comment header and is dropped. Throws DbError unless the versions are
/// 1, 2, 3, ... in order.
std::vector<Migration> parse_migrations(std::string_view sql_text);

/// The migrations compiled into this build, in order.
const std::vector<Migration>& builtin_migrations();

/// The schema version this build writes (the last builtin migration).
int latest_schema_version();

/// The c2f magic in `PRAGMA application_id` ("C2FD").
inline constexpr int kApplicationId = 0x43324644;

}  // namespace c2f::db
