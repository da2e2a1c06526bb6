// Reliability: a writer killed with SIGKILL mid-run leaves integrity_check = ok and only whole
// trials; a reader in another process, while a writer runs, only ever sees whole trials.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "db/trial_logger.hpp"
#include "example_db.hpp"

namespace c2f::db {
namespace {

using testing::ScratchDir;

/// Forks a child that logs counted trials (see log_counted_trial) into `path`: `trials` of
/// them, or forever if `trials` < 0. The child exits 0 when done, 3 on an error.
pid_t fork_writer(const std::string& path, int trials) {
  const pid_t child = ::fork();
  if (child != 0) return child;
  int code = 0;
  try {
    auto database = Database::open(path, OpenMode::kReadWrite);
    TrialLogger logger(database, RunInfo{});
    for (int i = 0; trials < 0 || i < trials; ++i)
      testing::log_counted_trial(logger, i, 100 + 37 * (i % 7), 20 + i % 5);
    logger.finish_run();
  } catch (...) {
    code = 3;
  }
  ::_exit(code);
}

struct Snapshot {
  int trials = 0;
  int incomplete = 0;  ///< trials whose transitions or samples are not all there
};

/// One consistent read (a single statement is one read transaction).
Snapshot read_snapshot(Database& database) {
  Statement select = database.prepare(
      "SELECT t.ticks = (SELECT count(*) FROM transitions WHERE trial_id = t.id) "
      "AND t.pushes = (SELECT count(*) FROM samples WHERE trial_id = t.id) FROM trials AS t");
  Snapshot snapshot;
  while (select.step()) {
    ++snapshot.trials;
    if (select.column_int(0) != 1) ++snapshot.incomplete;
  }
  return snapshot;
}

/// Polls until at least `trials` trials are visible; false after a 60 s safety deadline.
bool wait_for_trials(const std::string& path, int trials) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    auto database = Database::open(path, OpenMode::kReadOnly);
    if (read_snapshot(database).trials >= trials) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

TEST(Reliability, KillNineLeavesOnlyWholeTrials) {
  ScratchDir dir;
  const std::string path = dir.file("trials.db");
  { auto database = Database::open(path, OpenMode::kReadWrite); }
  const pid_t child = fork_writer(path, -1);
  ASSERT_GT(child, 0);
  const bool started = wait_for_trials(path, 30);
  ::kill(child, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(started) << "the writer never committed 30 trials";
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the writer ended before the kill";

  auto database = Database::open(path, OpenMode::kReadWrite);  // recovers the WAL
  EXPECT_EQ(database.integrity_check(), "ok");
  EXPECT_EQ(database.query_text("PRAGMA foreign_key_check"), "");
  const Snapshot after = read_snapshot(database);
  EXPECT_GE(after.trials, 30);
  EXPECT_EQ(after.incomplete, 0);
  // The killed run reads as interrupted; indices are contiguous from 0 (no trial lost midway).
  EXPECT_EQ(database.query_text("SELECT status FROM runs"), "running");
  EXPECT_EQ(database.query_text("SELECT max(trial_index) + 1 = count(*) FROM trials"), "1");
  // And the database takes new runs.
  TrialLogger logger(database, RunInfo{});
  testing::log_counted_trial(logger, 0, 5, 5);
  EXPECT_EQ(read_snapshot(database).incomplete, 0);
}

TEST(Reliability, ConcurrentReaderSeesOnlyWholeTrials) {
  ScratchDir dir;
  const std::string path = dir.file("trials.db");
  { auto database = Database::open(path, OpenMode::kReadWrite); }
  constexpr int kTrials = 150;
  const pid_t child = fork_writer(path, kTrials);
  ASSERT_GT(child, 0);
  auto reader = Database::open(path, OpenMode::kReadOnly);
  int snapshots = 0, partial_views = 0, incomplete = 0, last_seen = 0;
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (::waitpid(child, &status, WNOHANG) == 0 && std::chrono::steady_clock::now() < deadline) {
    const Snapshot snapshot = read_snapshot(reader);
    ++snapshots;
    incomplete += snapshot.incomplete;
    if (snapshot.trials > 0 && snapshot.trials < kTrials) ++partial_views;
    EXPECT_GE(snapshot.trials, last_seen);
    last_seen = snapshot.trials;
  }
  if (std::chrono::steady_clock::now() >= deadline) {
    ::kill(child, SIGKILL);
    ::waitpid(child, &status, 0);
    FAIL() << "the writer did not finish";
  }
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(incomplete, 0);
  EXPECT_GT(partial_views, 0) << "the reader never ran while the writer was mid-run (" << snapshots << " reads)";
  EXPECT_EQ(read_snapshot(reader).trials, kTrials);
}

}  // namespace
}  // namespace c2f::db
