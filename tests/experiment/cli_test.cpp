// `c2f experiment` end to end, on tiny plans: --jobs gives identical results, --resume skips the
// logged trials and ends where an uninterrupted run ends, the --json shape, bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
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

Result run_c2f(const std::vector<std::string>& args, const fs::path& dir) {
  const fs::path err_file = dir / "stderr.txt";
  // Appended piecewise: GCC 12 reports a false -Wrestrict for `" " + std::string` chains.
  std::string command = "cd ";
  command += quote(dir.string());
  command += " && ";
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
    return {"experiment", "fine", "--objects", "cuboid", "--trials", "2", "--seed", "11",
            "--jobs", std::to_string(jobs), "--db", (dir_ / db).string(), "--json"};
  }
  fs::path dir_;
};

nlohmann::ordered_json parse(const Result& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  return nlohmann::ordered_json::parse(r.out);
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
    for (const char* key : {"trial_index", "method", "object", "position_index", "orientation_index", "seed",
                            "initial_x_mm", "initial_y_mm", "initial_theta_deg", "final_x_mm", "final_y_mm",
                            "final_theta_deg", "error_x_mm", "error_y_mm", "error_theta_deg", "status", "reason",
                            "sim_time_s", "ticks", "pushes"}) {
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
    std::fputs("<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\"><BehaviorTree ID=\"Main\"><Sequence>"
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
  const Result with_paper = run_c2f({"experiment", "fine", "--objects", "cuboid", "--trials", "2", "--seed", "11",
                                     "--jobs", "2", "--no-db"},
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

}  // namespace
