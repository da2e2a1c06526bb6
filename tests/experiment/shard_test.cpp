// Shards of a plan (app/experiment/shard.hpp) and the Slurm batch scripts
// (app/experiment/slurm_sweep.hpp): every trial in exactly one shard, unchanged; the scripts
// run each shard into its own database with --resume and merge them after the array.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "app/experiment/experiment.hpp"
#include "app/experiment/shard.hpp"
#include "app/experiment/slurm_sweep.hpp"
#include "db/database.hpp"
#include "db/trial_logger.hpp"

namespace c2f::app::experiment {
namespace {

std::vector<sim::NamedPose> three_positions() {
  return {{"p1", {0.25, 0.0, 0.0}}, {"p2", {0.28, 0.05, 0.0}}, {"p3", {0.30, -0.05, 0.0}}};
}

TEST(ShardSpec, ParsesKOverNAndRefusesTheRest) {
  const ShardSpec s = parse_shard_spec("2/4");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 4);
  EXPECT_EQ(to_string(s), "2/4");
  EXPECT_EQ(parse_shard_spec("1/1").count, 1);
  for (const char* bad :
       {"0/4", "5/4", "4", "/4", "2/", "a/b", "2/4x", "-1/4", "1/0", " 1/2", "2/4/8", "1/99999999999"}) {
    EXPECT_THROW(parse_shard_spec(bad), ExperimentBadInput) << bad;
  }
  try {
    parse_shard_spec("5/4");
  } catch (const ExperimentBadInput& e) {
    EXPECT_NE(e.message.find("--shard '5/4'"), std::string::npos) << e.message;
  }
}

TEST(ShardPlan, TheShardsCoverThePlanExactlyOnceWithTheSameTrials) {
  const std::vector<TrialSpec> plan =
      fine_plan({"cuboid", "hexagon", "octagon"}, {"single", "multi"}, 10, three_positions(), 7);
  ASSERT_EQ(plan.size(), 60u);
  for (const int n : {1, 2, 3, 4, 7, 60, 61}) {
    std::map<int, int> times;
    std::size_t largest = 0, smallest = plan.size();
    for (int k = 1; k <= n; ++k) {
      const std::vector<TrialSpec> mine = shard_plan(plan, {k, n});
      largest = std::max(largest, mine.size());
      smallest = std::min(smallest, mine.size());
      for (std::size_t i = 0; i < mine.size(); ++i) {
        const TrialSpec& t = mine[i];
        ++times[t.index];
        const TrialSpec& original = plan.at(static_cast<std::size_t>(t.index));
        EXPECT_EQ(t.seed, original.seed);
        EXPECT_EQ(t.object, original.object);
        EXPECT_EQ(t.method, original.method);
        EXPECT_EQ(t.initial_name, original.initial_name);
        EXPECT_EQ(t.orientation_index, original.orientation_index);
        if (i > 0) {
          EXPECT_LT(mine[i - 1].index, t.index);  // plan order
        }
        EXPECT_TRUE(in_shard(t.index, {k, n}));
      }
    }
    EXPECT_EQ(times.size(), plan.size()) << n;
    for (const auto& [index, count] : times) EXPECT_EQ(count, 1) << "trial " << index << " of " << n << " shards";
    EXPECT_LE(largest - smallest, 1u) << n;  // round-robin: balanced
  }
  // Round-robin spreads each object and method over the shards.
  const std::vector<TrialSpec> first = shard_plan(plan, {1, 4});
  std::map<std::pair<std::string, std::string>, int> kinds;
  for (const TrialSpec& t : first) ++kinds[{t.object, t.method}];
  EXPECT_EQ(kinds.size(), 6u);
}

TEST(SlurmScripts, ArrayListsAndQuoting) {
  EXPECT_EQ(array_list({1, 2, 3, 4}), "1-4");
  EXPECT_EQ(array_list({2}), "2");
  EXPECT_EQ(array_list({1, 3, 4, 6}), "1,3-4,6");
  EXPECT_EQ(array_list({}), "");
  EXPECT_EQ(shell_quote("a b"), "'a b'");
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
}

TEST(SlurmScripts, OneTaskPerShardIntoItsDatabaseWithResumeThenAMerge) {
  SlurmSweep s;
  s.c2f_binary = "/opt/c2f/bin/c2f";
  s.arguments = {"experiment", "fine", "--objects", "cuboid", "--trials", "10", "--set", "note=a b"};
  s.dir = "/scratch/sweep";
  s.shards = 4;
  s.jobs = 2;
  s.partition = "short";
  s.time_limit = "01:00:00";
  const std::string array = array_script(s);
  for (const char* line :
       {"#!/bin/bash\n", "#SBATCH --array=1-4\n", "#SBATCH --partition=short\n", "#SBATCH --time=01:00:00\n",
        "#SBATCH --cpus-per-task=2\n", "#SBATCH --output=/scratch/sweep/shard_%a.out\n", "K=${SLURM_ARRAY_TASK_ID:?"}) {
    EXPECT_NE(array.find(line), std::string::npos) << line << "\n" << array;
  }
  EXPECT_NE(array.find("exec '/opt/c2f/bin/c2f' 'experiment' 'fine' '--objects' 'cuboid' '--trials' '10' '--set' "
                       "'note=a b' \\\n  --shard \"$K/4\" --db '/scratch/sweep'/shard_\"$K\".db --resume --jobs 2"),
            std::string::npos)
      << array;
  const std::string merge = merge_script(s);
  EXPECT_NE(merge.find("#SBATCH --partition=short\n"), std::string::npos) << merge;
  EXPECT_EQ(merge.find("--array"), std::string::npos) << merge;
  EXPECT_NE(merge.find("db merge '/scratch/sweep/merged.db' \\\n  '/scratch/sweep/shard_1.db'"), std::string::npos)
      << merge;
  EXPECT_NE(merge.find("'/scratch/sweep/shard_4.db'\n"), std::string::npos) << merge;
  EXPECT_EQ(shard_database("/scratch/sweep", 3), "/scratch/sweep/shard_3.db");
}

TEST(SlurmScripts, UnfinishedShardsAreTheMissingOrUnfinishedDatabases) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "c2f_unfinished_shards_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string sweep = "c2f experiment fine --trials 2";
  const auto write = [&](int k, const std::string& command, bool finish) {
    auto database = db::Database::open(shard_database(dir.string(), k), db::OpenMode::kReadWrite);
    db::RunInfo run;
    run.command = command;
    db::TrialLogger logger(database, run);
    if (finish) logger.finish_run();
  };
  write(1, sweep + " --shard 1/4", true);
  write(2, sweep + " --shard 2/4", false);          // killed: aborted
  write(4, sweep + " --seed 3 --shard 4/4", true);  // another sweep's
  EXPECT_EQ(unfinished_shards(dir.string(), sweep, 4), (std::vector<int>{2, 3, 4}));
  write(2, sweep + " --shard 2/4", true);  // resumed to the end (a newer run)
  EXPECT_EQ(unfinished_shards(dir.string(), sweep, 4), (std::vector<int>{3, 4}));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace c2f::app::experiment
