// Database: create, migrate, and refuse what is not ours — without changing a byte of it.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "db/database.hpp"
#include "db/migrations.hpp"
#include "example_db.hpp"

namespace c2f::db {
namespace {

using testing::read_bytes;
using testing::ScratchDir;

/// Runs `sql` on `path` with a plain SQLite connection (not ours).
void raw_exec(const std::string& path, const std::string& sql) {
  sqlite3* connection = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &connection), SQLITE_OK);
  char* message = nullptr;
  const int code = sqlite3_exec(connection, sql.c_str(), nullptr, nullptr, &message);
  const std::string text = message ? message : "";
  sqlite3_free(message);
  sqlite3_close(connection);
  ASSERT_EQ(code, SQLITE_OK) << text;
}

/// Expects open() to throw a DbError whose message contains `needle`.
void expect_refused(const std::string& path, OpenMode mode, const std::string& needle, int busy_timeout_ms = 5000) {
  OpenOptions options;
  options.busy_timeout_ms = busy_timeout_ms;
  try {
    Database::open(path, mode, options);
    FAIL() << "opened " << path;
  } catch (const DbError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << "message should name the file: " << e.what();
  }
}

TEST(Migrations, ParsedFromEmbeddedSchema) {
  const auto& steps = builtin_migrations();
  ASSERT_GE(steps.size(), 2u);
  for (std::size_t i = 0; i < steps.size(); ++i) EXPECT_EQ(steps[i].version, static_cast<int>(i) + 1);
  EXPECT_NE(steps[0].sql.find("CREATE TABLE runs"), std::string::npos);
  EXPECT_NE(steps[1].sql.find("CREATE VIEW table3"), std::string::npos);
  EXPECT_EQ(latest_schema_version(), static_cast<int>(steps.size()));
}

TEST(Migrations, MarkersMustCountUp) {
  EXPECT_EQ(parse_migrations("-- header\n-- @migration 1\nA;\n-- @migration 2\nB;\n").size(), 2u);
  EXPECT_THROW(parse_migrations("-- @migration 1\nA;\n-- @migration 3\nB;\n"), DbError);
  EXPECT_THROW(parse_migrations("-- @migration x\n"), DbError);
}

TEST(Database, CreatesWithWalForeignKeysAndVersion) {
  ScratchDir dir;
  const std::string path = dir.file("trials.db");
  auto database = Database::open(path, OpenMode::kReadWrite);
  EXPECT_EQ(database.schema_version(), latest_schema_version());
  EXPECT_EQ(database.query_text("PRAGMA journal_mode"), "wal");
  EXPECT_EQ(database.query_text("PRAGMA foreign_keys"), "1");
  EXPECT_EQ(database.query_text("PRAGMA application_id"), std::to_string(kApplicationId));
  EXPECT_EQ(database.query_text("SELECT count(*) FROM sqlite_schema WHERE name IN ('runs', 'trials', "
                                "'transitions', 'skill_events', 'localisations', 'samples', 'table2', 'table3')"),
            "8");
  EXPECT_EQ(database.integrity_check(), "ok");
}

// A new file is created at synchronous=OFF (nothing in it to protect); trials must not be.
TEST(Database, WritersUseSynchronousNormalOnNewAndExistingFiles) {
  ScratchDir dir;
  const std::string path = dir.file("trials.db");
  {
    auto created = Database::open(path, OpenMode::kReadWrite);
    EXPECT_EQ(created.query_text("PRAGMA synchronous"), "1");  // 1 = NORMAL
  }
  auto reopened = Database::open(path, OpenMode::kReadWrite);
  EXPECT_EQ(reopened.query_text("PRAGMA synchronous"), "1");
  EXPECT_EQ(reopened.schema_version(), latest_schema_version());
  EXPECT_EQ(reopened.integrity_check(), "ok");
}

// Opening a closed database writes the first frame of its (empty) WAL, header included, so
// that the run row's commit before the first trial appends to it instead of starting the WAL
// (which would fsync the header). A WAL that already holds another connection's frames is
// left to SQLite: nothing is written at open.
TEST(Database, OpenWritesTheFirstFrameOfAnEmptyWalOnly) {
  ScratchDir dir;
  const std::string path = dir.file("trials.db");
  const std::string wal = path + "-wal";
  const auto page_size =
      static_cast<std::uintmax_t>(std::stoi(Database::open(path, OpenMode::kReadWrite).query_text("PRAGMA page_size")));
  const std::uintmax_t header = 32, frame = 24 + page_size;  // sqlite.org/fileformat2.html#walformat
  {
    auto writer = Database::open(path, OpenMode::kReadWrite);
    EXPECT_EQ(std::filesystem::file_size(wal), header + frame);
    EXPECT_EQ(writer.query_text("PRAGMA synchronous"), "1");  // 1 = NORMAL, for everything after
    writer.execute("CREATE TABLE notes (text TEXT); INSERT INTO notes VALUES ('kept')");
    const std::uintmax_t after_write = std::filesystem::file_size(wal);
    EXPECT_GT(after_write, header + frame);
    // A second connection while the first holds frames: the WAL is not empty, nothing added.
    auto second = Database::open(path, OpenMode::kReadWrite);
    EXPECT_EQ(std::filesystem::file_size(wal), after_write);
    EXPECT_EQ(second.query_text("PRAGMA synchronous"), "1");
    EXPECT_EQ(second.query_text("SELECT text FROM notes"), "kept");
  }
  EXPECT_FALSE(std::filesystem::exists(wal));  // checkpointed into the file and deleted at close
  auto reader = Database::open(path, OpenMode::kReadOnly);
  EXPECT_EQ(reader.query_text("SELECT text FROM notes"), "kept");
  EXPECT_EQ(reader.integrity_check(), "ok");
}

// The schema written at synchronous=OFF reaches the file itself when the writer closes: the
// main file alone (no -wal beside it) holds the whole schema.
TEST(Database, NewFileIsWholeWithoutItsWalAfterClose) {
  ScratchDir dir;
  const std::string path = dir.file("trials.db");
  { auto database = Database::open(path, OpenMode::kReadWrite); }
  EXPECT_FALSE(std::filesystem::exists(path + "-wal"));
  const std::string copy = dir.file("copy.db");
  std::filesystem::copy_file(path, copy);
  auto reader = Database::open(copy, OpenMode::kReadOnly);
  EXPECT_EQ(reader.schema_version(), latest_schema_version());
  EXPECT_EQ(reader.integrity_check(), "ok");
}

TEST(Database, ReopensAndReadsOnly) {
  ScratchDir dir;
  const std::string path = dir.file("trials.db");
  { auto database = Database::open(path, OpenMode::kReadWrite); }
  { auto database = Database::open(path, OpenMode::kReadWrite); }
  auto reader = Database::open(path, OpenMode::kReadOnly);
  EXPECT_TRUE(reader.read_only());
  EXPECT_THROW(reader.execute("INSERT INTO runs (command, backend, version, started_at) VALUES ('x','y','z','w')"),
               DbError);
}

// `c2f db runs` and the other queries leave the directory as they found it: SQLite's read-only
// connections to a WAL database create -wal and -shm and leave them behind.
TEST(Database, ReadersLeaveNoWalOrShmBehind) {
  ScratchDir dir;
  const std::string path = dir.file("trials.db");
  {
    auto database = Database::open(path, OpenMode::kReadWrite);
    testing::write_example_run(database);
  }
  const auto no_companions = [&] {
    EXPECT_FALSE(std::filesystem::exists(path + "-wal"));
    EXPECT_FALSE(std::filesystem::exists(path + "-shm"));
  };
  no_companions();
  const std::string before = read_bytes(path);
  {
    auto reader = Database::open(path, OpenMode::kReadOnly);
    EXPECT_EQ(reader.query_text("SELECT count(*) FROM trials"), "12");
    EXPECT_THROW(reader.execute("DELETE FROM trials"), DbError);
  }
  no_companions();
  EXPECT_EQ(read_bytes(path), before);
  ASSERT_EQ(::chmod(path.c_str(), 0444), 0);
  {
    auto reader = Database::open(path, OpenMode::kReadOnly);
    EXPECT_EQ(reader.query_text("SELECT count(*) FROM trials"), "12");
  }
  no_companions();
  // While a writer is open, a reader sees its commits and the writer's files stay its own.
  ASSERT_EQ(::chmod(path.c_str(), 0644), 0);
  {
    auto writer = Database::open(path, OpenMode::kReadWrite);
    writer.execute("CREATE TABLE notes (text TEXT); INSERT INTO notes VALUES ('kept')");
    auto reader = Database::open(path, OpenMode::kReadOnly);
    EXPECT_EQ(reader.query_text("SELECT text FROM notes"), "kept");
  }
  no_companions();
}

TEST(Database, MigratesAnOlderVersion) {
  ScratchDir dir;
  const std::string path = dir.file("trials.db");
  {
    OpenOptions options;
    options.target_version = 1;
    auto old_database = Database::open(path, OpenMode::kReadWrite, options);
    EXPECT_EQ(old_database.schema_version(), 1);
    EXPECT_EQ(old_database.query_text("SELECT count(*) FROM sqlite_schema WHERE name = 'table3'"), "0");
  }
  expect_refused(path, OpenMode::kReadOnly, "older");
  auto database = Database::open(path, OpenMode::kReadWrite);
  EXPECT_EQ(database.schema_version(), latest_schema_version());
  EXPECT_EQ(database.query_text("PRAGMA user_version"), std::to_string(latest_schema_version()));
  EXPECT_EQ(database.query_text("SELECT count(*) FROM sqlite_schema WHERE name = 'table3'"), "1");
}

TEST(Database, MissingFileForReading) {
  ScratchDir dir;
  expect_refused(dir.file("absent.db"), OpenMode::kReadOnly, "no such database file");
  EXPECT_FALSE(std::filesystem::exists(dir.file("absent.db")));
}

TEST(Database, RefusesTextFileUnchanged) {
  ScratchDir dir;
  const std::string path = dir.file("notes.db");
  std::ofstream(path) << "these are my notes, not a database\n";
  const std::string before = read_bytes(path);
  expect_refused(path, OpenMode::kReadWrite, "not a c2f trial database");
  expect_refused(path, OpenMode::kReadOnly, "not a c2f trial database");
  EXPECT_EQ(read_bytes(path), before);
}

TEST(Database, RefusesOtherSqliteDatabaseUnchanged) {
  ScratchDir dir;
  const std::string path = dir.file("other.db");
  raw_exec(path, "CREATE TABLE recipes (name TEXT); INSERT INTO recipes VALUES ('soup');");
  const std::string before = read_bytes(path);
  expect_refused(path, OpenMode::kReadWrite, "not a c2f trial database");
  EXPECT_EQ(read_bytes(path), before);
}

TEST(Database, RefusesNewerVersionUnchanged) {
  ScratchDir dir;
  const std::string path = dir.file("future.db");
  { auto database = Database::open(path, OpenMode::kReadWrite); }
  raw_exec(path, "PRAGMA user_version = 99");
  const std::string before = read_bytes(path);
  expect_refused(path, OpenMode::kReadWrite, "newer c2f (schema version 99");
  expect_refused(path, OpenMode::kReadOnly, "newer c2f");
  EXPECT_EQ(read_bytes(path), before);
}

TEST(Database, RefusesReadOnlyFileForWritingUnchanged) {
  ScratchDir dir;
  const std::string path = dir.file("frozen.db");
  {
    auto database = Database::open(path, OpenMode::kReadWrite);
    testing::write_example_run(database);
  }
  ASSERT_EQ(::chmod(path.c_str(), 0444), 0);
  const std::string before = read_bytes(path);
  expect_refused(path, OpenMode::kReadWrite, "read-only");
  EXPECT_EQ(read_bytes(path), before);
  // Reading a read-only database is fine.
  auto reader = Database::open(path, OpenMode::kReadOnly);
  EXPECT_EQ(reader.query_text("SELECT count(*) FROM trials"), "12");
}

TEST(Database, RefusesLockedDatabaseUnchanged) {
  ScratchDir dir;
  const std::string path = dir.file("busy.db");
  { auto database = Database::open(path, OpenMode::kReadWrite); }
  const std::string before = read_bytes(path);
  sqlite3* holder = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &holder), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(holder, "BEGIN EXCLUSIVE", nullptr, nullptr, nullptr), SQLITE_OK);
  expect_refused(path, OpenMode::kReadWrite, "locked", 50);
  sqlite3_exec(holder, "ROLLBACK", nullptr, nullptr, nullptr);
  sqlite3_close(holder);
  EXPECT_EQ(read_bytes(path), before);
  EXPECT_NO_THROW(Database::open(path, OpenMode::kReadWrite));
}

}  // namespace
}  // namespace c2f::db
