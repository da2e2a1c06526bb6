#include "db/database.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <initializer_list>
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
    throw DbError(
        fmt::format("{}: the database is locked by another process (while {}); try again when it "
                    "has finished",
                    path, doing));
  }
  if (primary == SQLITE_NOTADB) throw DbError(fmt::format("{}: not a c2f trial database (not SQLite)", path));
  if (primary == SQLITE_READONLY) throw DbError(fmt::format("{}: the database file is read-only", path));
  throw DbError(fmt::format("{}: {} while {}", path, describe(connection, code), doing));
}

/// Steps `sql`, a query of one row, and returns its first `values.size()` columns as integers.
void query_ints(const std::string& path, sqlite3* connection, const char* sql, std::initializer_list<int*> values) {
  sqlite3_stmt* statement = nullptr;
  int code = sqlite3_prepare_v2(connection, sql, -1, &statement, nullptr);
  if (code != SQLITE_OK) fail_sqlite(path, connection, code, "reading the header");
  code = sqlite3_step(statement);
  if (code == SQLITE_ROW) {
    int column = 0;
    for (int* value : values) *value = sqlite3_column_int(statement, column++);
    code = SQLITE_DONE;
  }
  sqlite3_finalize(statement);
  if (code != SQLITE_DONE) fail_sqlite(path, connection, code, "reading the header");
}

int pragma_int(const std::string& path, sqlite3* connection, const char* sql) {
  int value = 0;
  query_ints(path, connection, sql, {&value});
  return value;
}

/// One statement, not three: each first use of SQLite's code costs, and `c2f run` pays it per trial.
Probe probe(const std::string& path, sqlite3* connection) {
  Probe result;
  query_ints(path, connection,
             "SELECT (SELECT application_id FROM pragma_application_id), (SELECT user_version FROM "
             "pragma_user_version), (SELECT count(*) FROM sqlite_schema)",
             {&result.application_id, &result.user_version, &result.object_count});
  return result;
}

/// True when the file must not be written: the OS says so, or (for root, whom the OS lets
/// write anything) no write permission bit is set at all.
bool file_is_read_only(const std::string& path) {
  if (::access(path.c_str(), W_OK) != 0) return true;
  const fs::perms perms = fs::status(path).permissions();
  return (perms & (fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write)) == fs::perms::none;
}

/// `file:PATH?immutable=1`, PATH absolute and percent-encoded where URIs need it.
std::string immutable_uri(const std::string& path) {
  std::error_code error;
  const fs::path absolute = fs::absolute(path, error).lexically_normal();
  std::string uri = "file:";
  for (const char c : error ? path : absolute.string()) {
    if (c == '%' || c == '?' || c == '#') {
      uri += fmt::format("%{:02x}", static_cast<unsigned char>(c));
    } else {
      uri += c;
    }
  }
  return uri + "?immutable=1";
}

/// True when `path`'s write-ahead log file exists and holds no bytes. False when in doubt.
bool wal_is_empty(const std::string& path) {
  std::error_code error;
  const std::uintmax_t size = fs::file_size(path + "-wal", error);
  return !error && size == 0;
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

  // A reader leaves no -wal or -shm beside the file. SQLite's read-only connection to a WAL
  // database creates both and cannot delete them at close (only a writer checkpoints), so:
  // - a file we may write and that has no WAL (no writer is running, none crashed) is opened
  //   read-write with PRAGMA query_only: as the last connection it removes both at close;
  // - a file nobody may write, without a WAL, is opened immutable (no locks, no -shm);
  // - when a WAL is already there, it belongs to a writer: a plain read-only connection.
  const bool has_wal = fs::exists(path + "-wal", error);
  const bool reader_may_write = !writing && exists && !has_wal && !file_is_read_only(path);
  const bool immutable = !writing && exists && !has_wal && !reader_may_write;
  int flags = writing ? (SQLITE_OPEN_READWRITE | (exists ? 0 : SQLITE_OPEN_CREATE)) : SQLITE_OPEN_READONLY;
  if (reader_may_write) flags = SQLITE_OPEN_READWRITE;
  if (immutable) flags |= SQLITE_OPEN_URI;
  const std::string name = immutable ? immutable_uri(path) : path;
  sqlite3* connection = nullptr;
  const int code = sqlite3_open_v2(name.c_str(), &connection, flags, nullptr);
  Database database(connection, path, !writing);
  if (code != SQLITE_OK) fail_sqlite(path, connection, code, "opening");
  sqlite3_extended_result_codes(connection, 1);
  sqlite3_busy_timeout(connection, options.busy_timeout_ms);
  if (reader_may_write) database.execute("PRAGMA query_only = ON");

  const Probe found = probe(path, connection);
  const int latest = latest_schema_version();
  const bool empty = found.application_id == 0 && found.user_version == 0 && found.object_count == 0;
  if (!empty && found.application_id != kApplicationId) {
    throw DbError(fmt::format("{}: not a c2f trial database (SQLite application_id {:#x}, {} schema objects)", path,
                              static_cast<unsigned>(found.application_id), found.object_count));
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
  // -journal file created and unlinked) is written with synchronous=OFF. An existing file (e.g.
  // rollback-journal, never written by c2f) is switched at SQLite's default synchronous=FULL.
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
  // The first frame written into a WAL also writes its header, and SQLite fsyncs that header
  // even at synchronous=NORMAL: a header rewritten over the frames of an earlier round of the
  // WAL must be on disk before the new frames, or a power cut could mix the two rounds. An
  // empty WAL has no earlier frames to mix with, and the WAL is empty at every open of a
  // closed database (the last connection checkpoints and deletes it). So when it is empty, this
  // transaction writes the WAL's first frame at synchronous=OFF: the new file's schema, or, on
  // an existing file that needs no migration, page 1 again, unchanged. The run row that
  // `c2f run` commits before its trial then appends to the WAL without an fsync. A power cut
  // before the WAL's next sync (the next checkpoint syncs the WAL before it writes the file)
  // loses that frame, which only repeats what the file holds, or the new schema, which the next
  // open writes again; the file stays consistent. Emptiness is checked under the write lock, so
  // no other connection adds frames meanwhile. Otherwise — a WAL with frames, or a migration
  // (which writes more, and is rare) — everything runs at NORMAL.
  const int latest = latest_schema_version();
  const int target = options.target_version > 0 ? std::min(options.target_version, latest) : latest;
  const auto begin = [&] {
    if (sqlite3_exec(connection_, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr) != SQLITE_OK) {
      fail_sqlite(path_, connection_, sqlite3_extended_errcode(connection_), "migrating");
    }
    // Read again under the write lock: another process may have migrated meanwhile.
    return pragma_int(path_, connection_, "PRAGMA user_version");
  };
  execute("PRAGMA synchronous = OFF");
  int found = begin();
  const bool first_frame = wal_is_empty(path_) && (new_file || found >= target);
  if (!first_frame) {
    sqlite3_exec(connection_, "ROLLBACK", nullptr, nullptr, nullptr);
    execute("PRAGMA synchronous = NORMAL");
    found = begin();
  }
  try {
    int version = found;
    const auto& steps = builtin_migrations();
    for (; version < target; ++version) {
      execute(steps.at(static_cast<std::size_t>(version)).sql);
      execute(fmt::format("PRAGMA application_id = {}; PRAGMA user_version = {}", kApplicationId, version + 1));
    }
    // Rewriting the version rewrites page 1 unchanged: the WAL's first frame, header included.
    if (first_frame && version == found) execute(fmt::format("PRAGMA user_version = {}", version));
    schema_version_ = version;
    execute("COMMIT");
  } catch (...) {
    sqlite3_exec(connection_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
  // In WAL mode synchronous=NORMAL keeps every commit atomic and the file consistent even after
  // a power cut (which may lose the latest commits, never part of one); kill -9 loses nothing.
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
