#include "db/database.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <utility>

#include "db/migrations.hpp"

namespace c2f::db {
namespace {

namespace fs = std::filesystem;

/// What the first look at a file found, without writing anything.
struct Probe {
  int application_id = 0;
  int user_version = 0;
  int object_count = 0;
};

std::string describe(sqlite3* connection, int code) {
  return fmt::format("{} ({})", sqlite3_errmsg(connection), sqlite3_errstr(code));
}

[[noreturn]] void fail_sqlite(const std::string& path, sqlite3* connection, int code, const char* doing) {
  const int primary = code & 0xff;
  if (primary == SQLITE_BUSY || primary == SQLITE_LOCKED) {
    throw DbError(fmt::format("{}: the database is locked by another process (while {}); try again when it "
                              "has finished",
                              path, doing));
  }
  if (primary == SQLITE_NOTADB) throw DbError(fmt::format("{}: not a c2f trial database (not SQLite)", path));
  if (primary == SQLITE_READONLY) throw DbError(fmt::format("{}: the database file is read-only", path));
  throw DbError(fmt::format("{}: {} while {}", path, describe(connection, code), doing));
}

int pragma_int(const std::string& path, sqlite3* connection, const char* sql) {
  sqlite3_stmt* statement = nullptr;
  int code = sqlite3_prepare_v2(connection, sql, -1, &statement, nullptr);
  if (code != SQLITE_OK) fail_sqlite(path, connection, code, "reading the header");
  int value = 0;
  code = sqlite3_step(statement);
  if (code == SQLITE_ROW) {
    value = sqlite3_column_int(statement, 0);
    code = SQLITE_DONE;
  }
  sqlite3_finalize(statement);
  if (code != SQLITE_DONE) fail_sqlite(path, connection, code, "reading the header");
  return value;
}

Probe probe(const std::string& path, sqlite3* connection) {
  Probe result;
  result.application_id = pragma_int(path, connection, "PRAGMA application_id");
  result.user_version = pragma_int(path, connection, "PRAGMA user_version");
  result.object_count = pragma_int(path, connection, "SELECT count(*) FROM sqlite_schema");
  return result;
}

/// True when the file must not be written: the OS says so, or (for root, whom the OS lets
/// write anything) no write permission bit is set at all.
bool file_is_read_only(const std::string& path) {
  if (::access(path.c_str(), W_OK) != 0) return true;
  const fs::perms perms = fs::status(path).permissions();
  return (perms & (fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write)) == fs::perms::none;
}

}  // namespace

Database::Database(sqlite3* connection, std::string path, bool read_only)
    : connection_(connection), path_(std::move(path)), read_only_(read_only) {}

Database::~Database() { sqlite3_close_v2(connection_); }

Database::Database(Database&& other) noexcept
    : connection_(std::exchange(other.connection_, nullptr)),
      path_(std::move(other.path_)),
      read_only_(other.read_only_),
      schema_version_(other.schema_version_) {}

Database& Database::operator=(Database&& other) noexcept {
  if (this != &other) {
    sqlite3_close_v2(connection_);
    connection_ = std::exchange(other.connection_, nullptr);
    path_ = std::move(other.path_);
    read_only_ = other.read_only_;
    schema_version_ = other.schema_version_;
  }
  return *this;
}

Database Database::open(const std::string& path, OpenMode mode, const OpenOptions& options) {
  const bool writing = mode == OpenMode::kReadWrite;
  std::error_code error;
  const bool exists = fs::exists(path, error);
  if (exists && !fs::is_regular_file(path, error)) throw DbError(fmt::format("{}: not a regular file", path));
  if (!exists && !writing) throw DbError(fmt::format("{}: no such database file", path));
  if (exists && writing && file_is_read_only(path)) {
    throw DbError(fmt::format("{}: the database file is read-only; cannot log to it", path));
  }

  const int flags = writing ? (SQLITE_OPEN_READWRITE | (exists ? 0 : SQLITE_OPEN_CREATE)) : SQLITE_OPEN_READONLY;
  sqlite3* connection = nullptr;
  const int code = sqlite3_open_v2(path.c_str(), &connection, flags, nullptr);
  Database database(connection, path, !writing);
  if (code != SQLITE_OK) fail_sqlite(path, connection, code, "opening");
  sqlite3_extended_result_codes(connection, 1);
  sqlite3_busy_timeout(connection, options.busy_timeout_ms);

  const Probe found = probe(path, connection);
  const int latest = latest_schema_version();
  const bool empty = found.application_id == 0 && found.user_version == 0 && found.object_count == 0;
  if (!empty && found.application_id != kApplicationId) {
    throw DbError(fmt::format("{}: not a c2f trial database (SQLite application_id {:#x}, {} schema objects)",
                              path, static_cast<unsigned>(found.application_id), found.object_count));
  }
  if (found.user_version > latest) {
    throw DbError(fmt::format("{}: written by a newer c2f (schema version {}; this build knows up to {})", path,
                              found.user_version, latest));
  }
  if (!writing) {
    if (empty) throw DbError(fmt::format("{}: empty file, not a c2f trial database", path));
    if (found.user_version < latest) {
      throw DbError(fmt::format("{}: schema version {} is older than this build's {}; run `c2f db migrate --db {}`",
                                path, found.user_version, latest, path));
    }
    database.schema_version_ = found.user_version;
    return database;
  }
  if (sqlite3_db_readonly(connection, "main") == 1) {
    throw DbError(fmt::format("{}: the database file is read-only; cannot log to it", path));
  }
  database.configure_writer(options, empty);
  return database;
}

void Database::configure_writer(const OpenOptions& options, bool new_file) {
  // An fsync on a busy disk takes from a millisecond to tens of them, and `c2f run` would pay
  // them before its one trial. Creating a new file needs none: an empty file has nothing to
  // lose, so its switch to WAL (page 1, through an in-memory rollback journal rather than a
  // -journal file created and unlinked), the new WAL's header and the schema are written with
  // synchronous=OFF. They become durable at the first checkpoint (at the latest when the
  // connection closes), whose synchronous=NORMAL syncs the WAL and then the file; a power cut
  // before it leaves at worst an empty file, which the next open creates afresh. Everything after the schema — every trial — is written at NORMAL. An
  // existing file (e.g. rollback-journal, never written by c2f) is switched at SQLite's
  // default synchronous=FULL and migrated at NORMAL.
  if (new_file) execute("PRAGMA synchronous = OFF; PRAGMA journal_mode = MEMORY");
  const std::string mode = [&] {
    try {
      return query_text("PRAGMA journal_mode = WAL");
    } catch (const DbError&) {
      fail_sqlite(path_, connection_, sqlite3_extended_errcode(connection_), "switching to WAL");
    }
  }();
  if (mode != "wal") {
    throw DbError(fmt::format("{}: cannot switch to WAL journaling (journal_mode is {})", path_, mode));
  }
  // In WAL mode synchronous=NORMAL keeps every commit atomic and the file consistent even after
  // a power cut (which may lose the latest commits, never part of one); kill -9 loses nothing.
  if (!new_file) execute("PRAGMA synchronous = NORMAL");
  const int latest = latest_schema_version();
  const int target = options.target_version > 0 ? std::min(options.target_version, latest) : latest;
  const int begin = sqlite3_exec(connection_, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr);
  if (begin != SQLITE_OK) fail_sqlite(path_, connection_, sqlite3_extended_errcode(connection_), "migrating");
  try {
    // Read again under the write lock: another process may have migrated meanwhile.
    int version = pragma_int(path_, connection_, "PRAGMA user_version");
    const auto& steps = builtin_migrations();
    for (; version < target; ++version) {
      execute(steps.at(static_cast<std::size_t>(version)).sql);
      execute(fmt::format("PRAGMA application_id = {}; PRAGMA user_version = {}", kApplicationId, version + 1));
    }
    schema_version_ = version;
    execute("COMMIT");
  } catch (...) {
    sqlite3_exec(connection_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
  execute("PRAGMA foreign_keys = ON; PRAGMA synchronous = NORMAL");
}

void Database::execute(std::string_view sql) {
  const std::string text(sql);
  char* message = nullptr;
  const int code = sqlite3_exec(connection_, text.c_str(), nullptr, nullptr, &message);
  if (code != SQLITE_OK) {
    const std::string reason = message ? message : sqlite3_errstr(code);
    sqlite3_free(message);
    const int primary = code & 0xff;
    if (primary == SQLITE_BUSY || primary == SQLITE_LOCKED || primary == SQLITE_READONLY) {
      fail_sqlite(path_, connection_, code, "writing");
    }
    throw DbError(fmt::format("{}: {}", path_, reason));
  }
}

std::string Database::query_text(std::string_view sql) {
  Statement statement(connection_, sql);
  return statement.step() ? statement.column_text(0) : std::string{};
}

std::string Database::integrity_check() {
  Statement statement(connection_, "PRAGMA integrity_check");
  std::string result;
  while (statement.step()) {
    if (!result.empty()) result += "\n";
    result += statement.column_text(0);
  }
  return result;
}

Transaction::Transaction(Database& database) : database_(database) { database_.execute("BEGIN IMMEDIATE"); }

Transaction::~Transaction() {
  if (open_) sqlite3_exec(database_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::commit() {
  database_.execute("COMMIT");
  open_ = false;
}

}  // namespace c2f::db
