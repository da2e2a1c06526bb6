// `c2f experiment` end to end, on tiny plans: --jobs gives identical results, --resume skips the
// logged trials and ends where an uninterrupted run ends, the --json shape, bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Result {
  int exit_code = -1;
  std::string out, err;
};

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') {
      q.append("'\\''");
    } else {
      q.push_back(c);
    }
  }
  q.push_back('\'');
  return q;
}

/// Runs c2f in `dir`; `env` (e.g. "PATH=...") is put before the command.
Result run_c2f(const std::vector<std::string>& args, const fs::path& dir, const std::string& env = "") {
  const fs::path err_file = dir / "stderr.txt";
  // Appended piecewise: GCC 12 reports a false -Wrestrict for `" " + std::string` chains.
  std::string command = "cd ";
  command += quote(dir.string());
  command += " && ";
  command += env;
  command += env.empty() ? "" : " ";
  command += quote(C2F_BINARY);
  for (const std::string& a : args) {
    command += ' ';
    command += quote(a);
  }
  command += " 2>";
  command += quote(err_file.string());
  Result r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (FILE* f = std::fopen(err_file.string().c_str(), "r")) {
    while ((n = std::fread(buffer.data(), 1, buffer.size(), f)) > 0) r.err.append(buffer.data(), n);
    std::fclose(f);
  }
  return r;
}

class ExperimentCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::mt19937_64 rng(static_cast<std::uint64_t>(::testing::UnitTest::GetInstance()->random_seed()) ^
                        std::hash<std::string>{}(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    dir_ = fs::temp_directory_path() / ("c2f_experiment_test_" + std::to_string(rng()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// The tiny fine plan: one object, both methods, 2 trials each (two initial positions).
  std::vector<std::string> tiny_fine(const std::string& db, int jobs) const {
    return {"experiment", "fine",   "--objects",          "cuboid", "--trials",           "2",     "--seed",
            "11",         "--jobs", std::to_string(jobs), "--db",   (dir_ / db).string(), "--json"};
  }
  fs::path dir_;
};

nlohmann::ordered_json parse(const Result& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  return nlohmann::ordered_json::parse(r.out);
}

/// The multi-stage mean |x| of corner `i` of a --friction-sweep --json.
double corner_x(const nlohmann::ordered_json& sweep, std::size_t i) {
  return sweep["corners"][i]["rows"][0]["x_mm"][0].get<double>();
}

/// What must not depend on --jobs or on interruption: the per-trial results in the database.
nlohmann::json trial_results(const fs::path& dir, const std::string& db, std::int64_t run) {
  const Result r = run_c2f({"db", "export", "--table", "trials", "--json", "--run", std::to_string(run), "--db",
                            (dir / db).string()},
                           dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json rows = nlohmann::json::parse(r.out);
  nlohmann::json kept = nlohmann::json::array();
  for (const auto& row : rows.is_object() && rows.contains("rows") ? rows["rows"] : rows) {
    nlohmann::json k;
    for (const char* key : {"trial_index",
                            "method",
                            "object",
                            "position_index",
                            "orientation_index",
                            "seed",
                            "initial_x_mm",
                            "initial_y_mm",
                            "initial_theta_deg",
                            "final_x_mm",
                            "final_y_mm",
                            "final_theta_deg",
                            "error_x_mm",
                            "error_y_mm",
                            "error_theta_deg",
                            "status",
                            "reason",
                            "sim_time_s",
                            "ticks",
                            "pushes"}) {
      k[key] = row.contains(key) ? row[key] : nlohmann::json("missing");
    }
    kept.push_back(k);
  }
  return kept;
}

// Trials run in worker processes with --jobs > 1 (sim/world.cpp reseeds ODE's process-wide
// dRand before every step, so threads would race on it): the numbers must be the same bits.
TEST_F(ExperimentCli, JobsTwoGivesTheSameResultsAsJobsOne) {
  const nlohmann::ordered_json one = parse(run_c2f(tiny_fine("one.db", 1), dir_));
  const nlohmann::ordered_json two = parse(run_c2f(tiny_fine("two.db", 2), dir_));
  EXPECT_EQ(one["rows"], two["rows"]);
  const nlohmann::json a = trial_results(dir_, "one.db", one["run"].get<std::int64_t>());
  const nlohmann::json b = trial_results(dir_, "two.db", two["run"].get<std::int64_t>());
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(a, b);
  // The trials ran in two processes but were logged in plan order.
  for (std::size_t i = 0; i < b.size(); ++i) EXPECT_EQ(b[i]["trial_index"], static_cast<int>(i));
}

TEST_F(ExperimentCli, AFaultKeepsTheTicksAndSimulatedTimeReached) {
  // Three RUNNING ticks, then the Script throws on tick 4.
  const fs::path tree = dir_ / "throws.xml";
  {
    std::FILE* f = std::fopen(tree.string().c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(
        "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\"><BehaviorTree ID=\"Main\"><Sequence>"
        "<Scripted statuses=\"RUNNING;RUNNING;RUNNING;SUCCESS\"/><Script code=\"y := missing\"/>"
        "</Sequence></BehaviorTree></root>\n",
        f);
    std::fclose(f);
  }
  for (int jobs : {1, 2}) {
    const std::string db = "fault" + std::to_string(jobs) + ".db";
    const nlohmann::ordered_json j =
        parse(run_c2f({"experiment", "fine", "--objects", "cuboid", "--trials", "2", "--methods", "multi", "--tree",
                       tree.string(), "--jobs", std::to_string(jobs), "--db", (dir_ / db).string(), "--json"},
                      dir_));
    const nlohmann::json rows = trial_results(dir_, db, j["run"].get<std::int64_t>());
    ASSERT_EQ(rows.size(), 2u);
    for (const auto& row : rows) {
      EXPECT_EQ(row["status"], "fault") << row;
      EXPECT_NE(row["reason"].get<std::string>().find("error while ticking"), std::string::npos) << row;
      EXPECT_EQ(row["ticks"], 4) << row;
      EXPECT_NEAR(row["sim_time_s"].get<double>(), 0.06, 1e-9) << row;
    }
  }
}

TEST_F(ExperimentCli, JsonShape) {
  const nlohmann::ordered_json j = parse(run_c2f(tiny_fine("shape.db", 1), dir_));
  ASSERT_TRUE(j.is_object());
  EXPECT_TRUE(j["run"].is_number_integer());
  EXPECT_TRUE(j["wall_time_s"].is_number());
  EXPECT_GT(j["wall_time_s"].get<double>(), 0.0);
  ASSERT_TRUE(j["rows"].is_array());
  ASSERT_EQ(j["rows"].size(), 2u);
  EXPECT_EQ(j["rows"][0]["method"], "single");
  EXPECT_EQ(j["rows"][1]["method"], "multi");
  for (const auto& row : j["rows"]) {
    std::vector<std::string> keys;
    for (const auto& [k, v] : row.items()) keys.push_back(k);
    EXPECT_EQ(keys, (std::vector<std::string>{"object", "method", "n", "successes", "x_mm", "y_mm", "theta_deg", "p_x",
                                              "p_y"}));
    EXPECT_EQ(row["object"], "cuboid");
    EXPECT_TRUE(row["n"].is_number_integer());
    EXPECT_LE(row["successes"].get<int>(), 2);
    if (row["n"].get<int>() > 0) {
      ASSERT_TRUE(row["x_mm"].is_array());
      EXPECT_EQ(row["x_mm"].size(), 2u);
      EXPECT_GE(row["x_mm"][0].get<double>(), 0.0);
      EXPECT_TRUE(row["theta_deg"].is_array());  // a cuboid has an orientation
    }
    EXPECT_TRUE(row["p_x"].is_null() || row["p_x"].is_number());
  }
  EXPECT_EQ(j["rows"][0]["p_x"], j["rows"][1]["p_x"]);

  // --no-db: the same numbers, no run kept.
  std::vector<std::string> args = tiny_fine("unused.db", 1);
  args.push_back("--no-db");
  const nlohmann::ordered_json none = parse(run_c2f(args, dir_));
  EXPECT_TRUE(none["run"].is_null());
  EXPECT_EQ(none["rows"], j["rows"]);
  EXPECT_FALSE(fs::exists(dir_ / "unused.db"));
}

TEST_F(ExperimentCli, VisionOnlyMethodHasItsRowsAndPValuesAgainstMultiStage) {
  std::vector<std::string> args = tiny_fine("vision.db", 2);
  args.insert(args.end(), {"--methods", "vision,multi"});
  const nlohmann::ordered_json j = parse(run_c2f(args, dir_));
  ASSERT_EQ(j["rows"].size(), 2u);
  EXPECT_EQ(j["rows"][0]["method"], "vision");
  EXPECT_EQ(j["rows"][0]["n"], 2) << j.dump();  // the table3 view has the vision trials
  EXPECT_TRUE(j["rows"][0]["theta_deg"].is_array());
  EXPECT_TRUE(j["rows"][1].contains("p_x_vision"));
  EXPECT_EQ(j["rows"][0]["p_y_vision"], j["rows"][1]["p_y_vision"]);
  // The printed table has the column; the database summary prints the same table.
  const Result table = run_c2f({"db", "summary", "--table", "3", "--db", (dir_ / "vision.db").string()}, dir_);
  EXPECT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find("Vision-only"), std::string::npos) << table.out;
}

TEST_F(ExperimentCli, FrictionSweepRunsTheFourCornersAndBadFrictionExitsTwo) {
  const nlohmann::ordered_json j = parse(run_c2f({"experiment", "fine", "--friction-sweep", "--objects", "cuboid",
                                                  "--trials", "1", "--jobs", "2", "--no-db", "--json"},
                                                 dir_));
  ASSERT_EQ(j["corners"].size(), 4u) << j.dump();
  EXPECT_EQ(j["corners"][1]["table_friction"], 0.065);
  EXPECT_EQ(j["corners"][1]["sensor_friction"], 1.0);
  for (const auto& corner : j["corners"]) {
    ASSERT_EQ(corner["rows"].size(), 1u);  // --methods multi by default
    EXPECT_EQ(corner["rows"][0]["method"], "multi");
    EXPECT_EQ(corner["rows"][0]["trials"], 1);
    EXPECT_TRUE(corner["rows"][0]["meets_acceptance"].is_boolean());
  }
  // The corners differ: friction reaches the trials.
  EXPECT_NE(corner_x(j, 0), corner_x(j, 3));
  for (const std::vector<std::string>& bad : {std::vector<std::string>{"--friction", "0.065"},
                                              {"--friction", "0,0.3"},
                                              {"--friction-sweep", "--friction", "0.1,0.3"},
                                              {"--friction-sweep", "--shard", "1/2"}}) {
    std::vector<std::string> args{"experiment", "fine", "--objects", "cuboid", "--trials", "1", "--no-db"};
    args.insert(args.end(), bad.begin(), bad.end());
    const Result r = run_c2f(args, dir_);
    EXPECT_EQ(r.exit_code, 2) << bad[0] << " " << bad[1] << ": " << r.err;
    EXPECT_NE(r.err.find("--friction"), std::string::npos) << r.err;
  }
}

TEST_F(ExperimentCli, ResumeSkipsLoggedTrialsAndEndsLikeAnUninterruptedRun) {
  std::vector<std::string> first = tiny_fine("resume.db", 1);
  first.insert(first.end(), {"--max-trials", "3"});
  const nlohmann::ordered_json partial = parse(run_c2f(first, dir_));
  const std::int64_t run = partial["run"].get<std::int64_t>();
  EXPECT_EQ(trial_results(dir_, "resume.db", run).size(), 3u);

  std::vector<std::string> again = tiny_fine("resume.db", 2);
  again.push_back("--resume");
  const nlohmann::ordered_json resumed = parse(run_c2f(again, dir_));
  EXPECT_EQ(resumed["run"].get<std::int64_t>(), run);  // the same run, reopened
  const nlohmann::ordered_json full = parse(run_c2f(tiny_fine("full.db", 1), dir_));
  EXPECT_EQ(resumed["rows"], full["rows"]);
  EXPECT_EQ(trial_results(dir_, "resume.db", run), trial_results(dir_, "full.db", full["run"].get<std::int64_t>()));

  // The run is finished now: --resume starts a new run instead of adding to it.
  const Result text = run_c2f({"db", "runs", "--db", (dir_ / "resume.db").string(), "--json"}, dir_);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("finished"), std::string::npos) << text.out;
  std::vector<std::string> third = tiny_fine("resume.db", 1);
  third.insert(third.end(), {"--resume", "--max-trials", "1"});
  const nlohmann::ordered_json fresh = parse(run_c2f(third, dir_));
  EXPECT_NE(fresh["run"].get<std::int64_t>(), run);
}

TEST_F(ExperimentCli, PrintedTableIsTheDatabaseSummaryWithThePaperBeside) {
  const std::string db = (dir_ / "table.db").string();
  const Result r = run_c2f({"experiment", "fine", "--objects", "cuboid", "--trials", "2", "--seed", "11", "--jobs", "1",
                            "--db", db, "--no-paper"},
                           dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Result summary = run_c2f({"db", "summary", "--table", "3", "--run", "1", "--db", db}, dir_);
  ASSERT_EQ(summary.exit_code, 0) << summary.err;
  EXPECT_NE(r.out.find(summary.out), std::string::npos) << r.out << "\n---\n" << summary.out;
  const Result with_paper =
      run_c2f({"experiment", "fine", "--objects", "cuboid", "--trials", "2", "--seed", "11", "--jobs", "2", "--no-db"},
              dir_);
  ASSERT_EQ(with_paper.exit_code, 0) << with_paper.err;
  EXPECT_NE(with_paper.out.find("\n  paper  "), std::string::npos) << with_paper.out;
  EXPECT_NE(with_paper.out.find("6.0 ± 3.1"), std::string::npos) << with_paper.out;
}

TEST_F(ExperimentCli, BadInputExitsTwoWithAMessage) {
  Result r = run_c2f({"experiment", "fine", "--objects", "teapot", "--no-db"}, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("teapot"), std::string::npos) << r.err;
  r = run_c2f({"experiment", "fine", "--trials", "0", "--no-db"}, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--trials"), std::string::npos) << r.err;
  r = run_c2f({"experiment", "fine", "--tree", (dir_ / "missing.xml").string(), "--no-db"}, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.xml"), std::string::npos) << r.err;
  r = run_c2f({"experiment", "coarse", "--set", "nokey", "--no-db"}, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("KEY=VALUE"), std::string::npos) << r.err;
}

/// Runs a shell command in `dir` (a generated batch script); returns its exit code.
int run_shell(const std::string& command, const fs::path& dir) {
  std::string full = "cd ";
  full += quote(dir.string());
  full += " && ";
  full += command;
  full += " >/dev/null 2>&1";
  const int status = std::system(full.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Every trial of a database (any run) as trial_results keeps them, by trial_index.
nlohmann::json all_trial_results(const fs::path& dir, const std::string& db) {
  const Result runs = run_c2f({"db", "runs", "--json", "--db", (dir / db).string()}, dir);
  EXPECT_EQ(runs.exit_code, 0) << runs.err;
  std::vector<nlohmann::json> rows;
  for (const auto& run : nlohmann::json::parse(runs.out)) {
    for (const auto& row : trial_results(dir, db, run["id"].get<std::int64_t>())) rows.push_back(row);
  }
  std::sort(rows.begin(), rows.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    return a["trial_index"].get<int>() < b["trial_index"].get<int>();
  });
  return nlohmann::json(rows);
}

std::string summary_json(const fs::path& dir, const std::string& db) {
  const Result r = run_c2f({"db", "summary", "--table", "3", "--json", "--db", (dir / db).string()}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out;
}

// The shards of a plan, merged, are the unsharded run: the same trials (seeds, results) and the
// same `c2f db summary` (bit for bit: the merged trials are in plan order).
TEST_F(ExperimentCli, ShardsMergedAreTheUnshardedRun) {
  (void)parse(run_c2f(tiny_fine("whole.db", 1), dir_));
  std::vector<std::string> merge{"db", "merge", (dir_ / "merged.db").string()};
  for (int k = 1; k <= 3; ++k) {  // 4 trials in 3 shards: trials {0, 3}, {1}, {2}
    const std::string db = "shard" + std::to_string(k) + ".db";
    std::vector<std::string> args = tiny_fine(db, k == 1 ? 2 : 1);
    args.insert(args.end(), {"--shard", std::to_string(k) + "/3"});
    const nlohmann::ordered_json j = parse(run_c2f(args, dir_));
    EXPECT_EQ(trial_results(dir_, db, j["run"].get<std::int64_t>()).size(), k == 1 ? 2u : 1u);
    merge.push_back((dir_ / db).string());
  }
  const Result merged = run_c2f(merge, dir_);
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_NE(merged.out.find("shards 1,2,3 of 3 (complete)"), std::string::npos) << merged.out;
  EXPECT_EQ(all_trial_results(dir_, "merged.db"), all_trial_results(dir_, "whole.db"));
  EXPECT_EQ(summary_json(dir_, "merged.db"), summary_json(dir_, "whole.db"));
  EXPECT_NE(summary_json(dir_, "merged.db").find("\"object\""), std::string::npos);

  // The run rows record the shard and the command.
  const Result runs =
      run_c2f({"db", "export", "--table", "runs", "--json", "--db", (dir_ / "shard2.db").string()}, dir_);
  ASSERT_EQ(runs.exit_code, 0) << runs.err;
  EXPECT_NE(runs.out.find("--shard 2/3"), std::string::npos) << runs.out;
  EXPECT_NE(runs.out.find("\"shard_count\": 3"), std::string::npos) << runs.out;
  EXPECT_NE(runs.out.find("\"shard_index\": 2"), std::string::npos) << runs.out;

  // Merging a shard again is refused and leaves the merged database as it was.
  const std::string before = [&] {
    std::ifstream in(dir_ / "merged.db", std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  const Result again = run_c2f({"db", "merge", (dir_ / "merged.db").string(), (dir_ / "shard2.db").string()}, dir_);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("shard 2/3"), std::string::npos) << again.err;
  std::ifstream in(dir_ / "merged.db", std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), before);
}

TEST_F(ExperimentCli, ResumingAFinishedShardDoesNothing) {
  std::vector<std::string> args = tiny_fine("s.db", 1);
  args.insert(args.end(), {"--shard", "2/4", "--max-trials", "1"});
  (void)parse(run_c2f(args, dir_));
  args.push_back("--resume");
  (void)parse(run_c2f(args, dir_));  // the shard's second trial, to the end
  const Result r = run_c2f(args, dir_);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("nothing to do"), std::string::npos) << r.err;
  const Result runs = run_c2f({"db", "runs", "--json", "--db", (dir_ / "s.db").string()}, dir_);
  const nlohmann::json j = nlohmann::json::parse(runs.out);
  ASSERT_EQ(j.size(), 1u) << runs.out;
  EXPECT_EQ(j[0]["trials"], 1);  // 4 trials, shard 2 of 4: trial 1
  EXPECT_EQ(j[0]["status"], "finished");
}

TEST_F(ExperimentCli, BadShardAndSlurmOptionsExitTwo) {
  for (const char* bad : {"0/4", "5/4", "x", "1/0", "2"}) {
    const Result r = run_c2f({"experiment", "fine", "--shard", bad, "--no-db"}, dir_);
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("--shard"), std::string::npos) << r.err;
  }
  Result r = run_c2f({"experiment", "fine", "--shards", "4", "--no-db"}, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--shards: only with --slurm"), std::string::npos) << r.err;
  r = run_c2f({"experiment", "fine", "--slurm", (dir_ / "s").string(), "--shard", "1/2"}, dir_);
  EXPECT_EQ(r.exit_code, 2);
  r = run_c2f({"experiment", "fine", "--slurm", (dir_ / "s").string(), "--shards", "0"}, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--shards 0"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "s" / "array.sbatch"));
}

// The Slurm flow with a stand-in sbatch (records its arguments, prints job ids) and the batch
// scripts run by hand as Slurm would: submitting again submits only the unfinished shards, and
// the merge job's database is the unsharded run.
TEST_F(ExperimentCli, SlurmScriptsSubmitOnlyUnfinishedShardsAndMergeToTheUnshardedRun) {
  fs::create_directories(dir_ / "bin");
  {
    std::ofstream sbatch(dir_ / "bin" / "sbatch");
    sbatch << "#!/bin/sh\necho \"$@\" >>" << quote((dir_ / "sbatch.log").string()) << "\necho $((100 + $(wc -l <"
           << quote((dir_ / "sbatch.log").string()) << ")))\n";
  }
  fs::permissions(dir_ / "bin" / "sbatch", fs::perms::owner_all);
  const std::string env = "PATH=" + quote((dir_ / "bin").string()) + ":\"$PATH\"";
  const fs::path sweep = dir_ / "sweep";
  const std::vector<std::string> args{"experiment", "fine",   "--objects", "cuboid",  "--trials",
                                      "2",          "--seed", "11",        "--slurm", sweep.string(),
                                      "--shards",   "2",      "--submit",  "--json"};
  nlohmann::json j = parse(run_c2f(args, dir_, env));
  EXPECT_EQ(j["array_job"], "101");
  EXPECT_EQ(j["merge_job"], "102");
  EXPECT_EQ(j["submitted_shards"], nlohmann::json::array({1, 2}));
  ASSERT_TRUE(fs::exists(sweep / "array.sbatch"));
  ASSERT_TRUE(fs::exists(sweep / "merge.sbatch"));
  {
    std::ifstream log(dir_ / "sbatch.log");
    std::string first, second;
    std::getline(log, first);
    std::getline(log, second);
    EXPECT_EQ(first, "--parsable --array=1-2 " + (sweep / "array.sbatch").string());
    EXPECT_EQ(second,
              "--parsable --dependency=afterok:101 --kill-on-invalid-dep=yes " + (sweep / "merge.sbatch").string());
  }
  EXPECT_EQ(run_shell("SLURM_ARRAY_TASK_ID=1 bash " + quote((sweep / "array.sbatch").string()), dir_), 0);
  EXPECT_EQ(run_shell("SLURM_ARRAY_TASK_ID=1 bash " + quote((sweep / "array.sbatch").string()), dir_), 0);  // no-op
  j = parse(run_c2f(args, dir_, env));
  EXPECT_EQ(j["submitted_shards"], nlohmann::json::array({2}));
  EXPECT_EQ(run_shell("SLURM_ARRAY_TASK_ID=2 bash " + quote((sweep / "array.sbatch").string()), dir_), 0);
  j = parse(run_c2f(args, dir_, env));
  EXPECT_EQ(j["submitted_shards"], nlohmann::json::array());
  EXPECT_TRUE(j["array_job"].is_null());
  EXPECT_EQ(run_shell("bash " + quote((sweep / "merge.sbatch").string()), dir_), 0);
  EXPECT_EQ(run_shell("bash " + quote((sweep / "merge.sbatch").string()), dir_), 0);  // rebuilt, not refused
  (void)parse(run_c2f(tiny_fine("whole.db", 1), dir_));
  EXPECT_EQ(summary_json(dir_, "sweep/merged.db"), summary_json(dir_, "whole.db"));
  EXPECT_EQ(all_trial_results(dir_, "sweep/merged.db"), all_trial_results(dir_, "whole.db"));
}

}  // namespace
