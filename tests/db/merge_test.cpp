// `c2f db merge` (db/merge.hpp): shards of a sweep merge into trials in plan order whose tables
// equal the unsharded run's; every refusal leaves OUT as it was (or absent) and no temporary file.
#include "db/merge.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "db/queries.hpp"
#include "db/tables.hpp"
#include "example_db.hpp"

namespace c2f::db {
namespace {

using testing::read_bytes;
using testing::ScratchDir;

constexpr const char* kSweep = testing::kExampleSweep;
using testing::ShardOptions;

void make_shard(const std::string& path, int k, int n, const ShardOptions& o = {}) {
  testing::write_example_shard(path, k, n, o);
}

std::string table3_json(const std::string& path) {
  auto database = Database::open(path, OpenMode::kReadOnly);
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : table3_summary(database)) rows.push_back(to_json(row));
  for (const auto& row : table2_summary(database)) rows.push_back(to_json(row));
  return rows.dump();
}

std::vector<int> trial_indices_by_id(const std::string& path) {
  auto database = Database::open(path, OpenMode::kReadOnly);
  std::vector<int> indices;
  for (const TrialRow& t : list_trials(database)) indices.push_back(t.info.trial_index);
  return indices;
}

std::int64_t count(const std::string& path, const char* table) {
  auto database = Database::open(path, OpenMode::kReadOnly);
  return std::stoll(database.query_text(fmt::format("SELECT count(*) FROM {}", table)));
}

/// The databases in the scratch folder (not the -wal and -shm files SQLite's readers leave): a
/// refused merge leaves no temporary file behind.
std::vector<std::string> files_in(const std::string& any_file) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(any_file).parent_path())) {
    const std::string name = e.path().filename().string();
    if (!name.ends_with("-wal") && !name.ends_with("-shm")) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

void expect_refused(const std::string& out, const std::vector<std::string>& inputs, const std::string& needle) {
  const bool existed = std::filesystem::exists(out);
  const std::string before = existed ? read_bytes(out) : "";
  const std::vector<std::string> files = files_in(inputs.front());
  try {
    merge_databases(out, inputs);
    ADD_FAILURE() << "merged, expected a refusal containing '" << needle << "'";
  } catch (const DbError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
  EXPECT_EQ(std::filesystem::exists(out), existed);
  if (existed) {
    EXPECT_EQ(read_bytes(out), before);
  }
  EXPECT_EQ(files_in(inputs.front()), files);
}

TEST(DbMerge, ShardsMergeInPlanOrderAndSummariseAsTheUnshardedRun) {
  ScratchDir dir;
  {
    auto whole = Database::open(dir.file("whole.db"), OpenMode::kReadWrite);
    testing::write_example_run(whole);
  }
  for (int k = 1; k <= 3; ++k) make_shard(dir.file(fmt::format("shard_{}.db", k)), k, 3);
  const MergeReport r =
      merge_databases(dir.file("merged.db"), {dir.file("shard_3.db"), dir.file("shard_1.db"), dir.file("shard_2.db")});
  EXPECT_EQ(r.runs_copied, 3);
  EXPECT_EQ(r.trials_copied, 12);
  EXPECT_EQ(r.shards, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(r.shard_count, 3);
  ASSERT_TRUE(r.sweep_command);
  EXPECT_EQ(*r.sweep_command, kSweep);

  EXPECT_EQ(trial_indices_by_id(dir.file("merged.db")), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}));
  EXPECT_EQ(table3_json(dir.file("merged.db")), table3_json(dir.file("whole.db")));
  for (const char* table : {"trials", "transitions", "samples", "localisations", "skill_events"}) {
    EXPECT_EQ(count(dir.file("merged.db"), table), count(dir.file("whole.db"), table)) << table;
  }
  // The runs keep their shard, in shard order; each trial is under its shard's run.
  auto merged = Database::open(dir.file("merged.db"), OpenMode::kReadOnly);
  EXPECT_EQ(merged.query_text("SELECT group_concat(shard_index) FROM (SELECT shard_index FROM runs ORDER BY id)"),
            "1,2,3");
  EXPECT_EQ(merged.query_text("SELECT count(*) FROM trials t JOIN runs r ON r.id = t.run_id "
                              "WHERE t.trial_index % 3 != r.shard_index - 1"),
            "0");
  EXPECT_EQ(merged.integrity_check(), "ok");
}

TEST(DbMerge, IntoAnOutThatHoldsSomeShardsGivesTheSameAsAllAtOnce) {
  ScratchDir dir;
  for (int k = 1; k <= 2; ++k) make_shard(dir.file(fmt::format("shard_{}.db", k)), k, 2);
  {
    auto other = Database::open(dir.file("out.db"), OpenMode::kReadWrite);
    testing::write_example_run(other);  // an unrelated run already in OUT stays, first
  }
  merge_databases(dir.file("out.db"), {dir.file("shard_2.db")});
  const MergeReport r = merge_databases(dir.file("out.db"), {dir.file("shard_1.db")});
  EXPECT_EQ(r.shards, (std::vector<int>{1, 2}));
  EXPECT_EQ(r.runs_total, 3);
  EXPECT_EQ(r.trials_total, 24);
  std::vector<int> expected;
  for (int i = 0; i < 12; ++i) expected.push_back(i);
  for (int i = 0; i < 12; ++i) expected.push_back(i);
  EXPECT_EQ(trial_indices_by_id(dir.file("out.db")), expected);
}

TEST(DbMerge, TheSameShardTwiceIsRefused) {
  ScratchDir dir;
  make_shard(dir.file("a.db"), 1, 2);
  std::filesystem::copy_file(dir.file("a.db"), dir.file("copy.db"));
  expect_refused(dir.file("out.db"), {dir.file("a.db"), dir.file("copy.db")}, "shard 1/2 of `");
  expect_refused(dir.file("out.db"), {dir.file("a.db"), dir.file("a.db")}, "given twice");
  // Already in OUT.
  merge_databases(dir.file("out.db"), {dir.file("a.db")});
  expect_refused(dir.file("out.db"), {dir.file("copy.db")}, "shard 1/2 of `");
  expect_refused(dir.file("out.db"), {dir.file("out.db")}, "is OUT itself");
}

TEST(DbMerge, ShardsOfDifferentSweepsOrThatDisagreeAreRefused) {
  ScratchDir dir;
  make_shard(dir.file("a.db"), 1, 2);
  ShardOptions other_command;
  other_command.sweep = "c2f experiment fine --objects cuboid,hexagon --trials 3 --seed 2";
  make_shard(dir.file("command.db"), 2, 2, other_command);
  expect_refused(dir.file("out.db"), {dir.file("a.db"), dir.file("command.db")}, "the command differs");
  make_shard(dir.file("count.db"), 2, 3);
  expect_refused(dir.file("out.db"), {dir.file("a.db"), dir.file("count.db")}, "the shard count differs");
  ShardOptions other_trees;
  other_trees.trees = "fedcba9876543210";
  make_shard(dir.file("trees.db"), 2, 2, other_trees);
  expect_refused(dir.file("out.db"), {dir.file("a.db"), dir.file("trees.db")}, "the trees differ");
  ShardOptions other_version;
  other_version.version = "0.0.1";
  make_shard(dir.file("version.db"), 2, 2, other_version);
  expect_refused(dir.file("out.db"), {dir.file("a.db"), dir.file("version.db")}, "the c2f version differs");
  make_shard(dir.file("scene.db"), 2, 2);
  {
    auto database = Database::open(dir.file("scene.db"), OpenMode::kReadWrite);
    database.execute("UPDATE runs SET scene_xml = COALESCE(scene_xml, '') || ' '");
  }
  expect_refused(dir.file("out.db"), {dir.file("a.db"), dir.file("scene.db")}, "the scene differs");
  // The same against a shard of the sweep already in OUT.
  merge_databases(dir.file("out.db"), {dir.file("a.db")});
  expect_refused(dir.file("out.db"), {dir.file("trees.db")}, "already in OUT, disagrees");
}

TEST(DbMerge, JunkNewerSchemaAndUnfinishedShardsAreRefused) {
  ScratchDir dir;
  make_shard(dir.file("a.db"), 1, 2);
  {
    std::ofstream junk(dir.file("junk.db"));
    junk << "this is not a database, just some text that is long enough to look like a file header........\n";
  }
  expect_refused(dir.file("out.db"), {dir.file("a.db"), dir.file("junk.db")}, "not a c2f trial database");
  make_shard(dir.file("future.db"), 2, 2);
  {
    auto database = Database::open(dir.file("future.db"), OpenMode::kReadWrite);
    database.execute("PRAGMA user_version = 99");
  }
  expect_refused(dir.file("out.db"), {dir.file("a.db"), dir.file("future.db")}, "newer c2f");
  ShardOptions running;
  running.status = "running";
  make_shard(dir.file("running.db"), 2, 2, running);
  expect_refused(dir.file("out.db"), {dir.file("a.db"), dir.file("running.db")}, "unfinished");
  // An OUT that exists and is refused stays as it was too.
  merge_databases(dir.file("out.db"), {dir.file("a.db")});
  expect_refused(dir.file("out.db"), {dir.file("junk.db")}, "not a c2f trial database");
  expect_refused(dir.file("junk.db"), {dir.file("a.db")}, "not a c2f trial database");
  expect_refused(dir.file("future.db"), {dir.file("a.db")}, "newer c2f");
}

TEST(DbMerge, RunsThatAreNotShardsAreCopiedWhole) {
  ScratchDir dir;
  {
    auto database = Database::open(dir.file("plain.db"), OpenMode::kReadWrite);
    testing::write_example_run(database);
    testing::write_example_run(database);
  }
  const MergeReport r = merge_databases(dir.file("out.db"), {dir.file("plain.db")});
  EXPECT_EQ(r.runs_copied, 2);
  EXPECT_EQ(r.trials_copied, 24);
  EXPECT_FALSE(r.sweep_command);
  for (const char* table : {"runs", "trials", "transitions", "samples", "localisations", "skill_events"}) {
    EXPECT_EQ(count(dir.file("out.db"), table), count(dir.file("plain.db"), table)) << table;
  }
}

}  // namespace
}  // namespace c2f::db
