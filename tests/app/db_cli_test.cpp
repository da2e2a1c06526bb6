// `c2f db ...` in-process: output and exit codes (0 fine, 2 bad input) of each subcommand.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "app/registry.hpp"
#include "example_db.hpp"

namespace c2f::app {
namespace {

struct Outcome {
  int exit_code = 0;
  std::string out, err;
};

/// Runs `c2f db <args>` as main.cpp would, capturing stdout and stderr.
Outcome run_db(std::vector<std::string> args) {
  CLI::App app{"c2f"};
  app.require_subcommand(1);
  CommandContext context;
  add_db_command(app, context);
  args.insert(args.begin(), {"c2f", "db"});
  std::vector<char*> argv;
  for (auto& arg : args) argv.push_back(arg.data());
  Outcome outcome;
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
    outcome.exit_code = context.exit_code;
  } catch (const CLI::ParseError& e) {
    outcome.exit_code = app.exit(e) == 0 ? 0 : kExitBadInput;
  }
  std::fflush(stdout);
  outcome.out = ::testing::internal::GetCapturedStdout();
  outcome.err = ::testing::internal::GetCapturedStderr();
  return outcome;
}

class DbCli : public ::testing::Test {
 protected:
  void SetUp() override {
    auto database = db::Database::open(path_, db::OpenMode::kReadWrite);
    db::testing::write_example_run(database);
  }
  db::testing::ScratchDir dir_;
  std::string path_ = dir_.file("trials.db");
};

TEST_F(DbCli, RunsAndTrials) {
  Outcome runs = run_db({"runs", "--db", path_});
  EXPECT_EQ(runs.exit_code, 0) << runs.err;
  EXPECT_NE(runs.out.find("c2f experiment fine --trials 3"), std::string::npos) << runs.out;
  Outcome json = run_db({"runs", "--db", path_, "--json"});
  EXPECT_EQ(nlohmann::json::parse(json.out).at(0).at("trials"), 12);
  Outcome trials = run_db({"trials", "--db", path_, "--object", "hexagon", "--method", "multi", "--json"});
  ASSERT_EQ(trials.exit_code, 0) << trials.err;
  EXPECT_EQ(nlohmann::json::parse(trials.out).size(), 3u);
  Outcome failures = run_db({"trials", "--db", path_, "--status", "failure"});
  EXPECT_NE(failures.out.find("lost contact"), std::string::npos) << failures.out;
  EXPECT_EQ(run_db({"trials", "--db", path_, "--status", "bogus"}).exit_code, kExitBadInput);
}

TEST_F(DbCli, ShowSummaryExport) {
  Outcome show = run_db({"show", "1", "--db", path_});
  EXPECT_EQ(show.exit_code, 0) << show.err;
  EXPECT_NE(show.out.find("PushStage1"), std::string::npos) << show.out;
  EXPECT_NE(show.out.find("stages:"), std::string::npos) << show.out;
  EXPECT_EQ(nlohmann::json::parse(run_db({"show", "1", "--db", path_, "--json"}).out).at("samples"), 6);
  Outcome missing = run_db({"show", "99", "--db", path_});
  EXPECT_EQ(missing.exit_code, kExitBadInput);
  EXPECT_NE(missing.err.find("no trial 99"), std::string::npos) << missing.err;

  Outcome table3 = run_db({"summary", "--table", "3", "--db", path_});
  EXPECT_NE(table3.out.find("Table III"), std::string::npos) << table3.out;
  EXPECT_NE(table3.out.find("0.0548"), std::string::npos) << table3.out;
  Outcome table2 = run_db({"summary", "--table", "2", "--run", "1", "--db", path_, "--json"});
  EXPECT_EQ(nlohmann::json::parse(table2.out).at(0).at("x_mm").at("n"), 6);
  EXPECT_EQ(run_db({"summary", "--table", "4", "--db", path_}).exit_code, kExitBadInput);

  Outcome csv = run_db({"export", "--csv", "--table", "table3", "--db", path_});
  EXPECT_EQ(csv.out.substr(0, csv.out.find('\n')),
            "run_id,trial_id,object,method,status,abs_error_x_mm,abs_error_y_mm,abs_error_theta_deg");
  EXPECT_EQ(run_db({"export", "--table", "nope", "--db", path_}).exit_code, kExitBadInput);
}

TEST_F(DbCli, Pictures) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"plot", "4", "-o", dir_.file("plot.png")},
        std::vector<std::string>{"grid", "--run", "1", "-o", dir_.file("grid.png"), "--cell", "150"},
        std::vector<std::string>{"timeline", "4", "-o", dir_.file("timeline.png")}}) {
    std::vector<std::string> with_db = args;
    with_db.insert(with_db.end(), {"--db", path_});
    const Outcome outcome = run_db(with_db);
    EXPECT_EQ(outcome.exit_code, 0) << outcome.err;
    EXPECT_FALSE(cv::imread(args[args[0] == "grid" ? 4 : 3]).empty()) << args[0];
  }
  EXPECT_EQ(run_db({"plot", "4", "-o", dir_.file("no/such/dir.png"), "--db", path_}).exit_code, kExitBadInput);
}

TEST_F(DbCli, NoSuchRunExitsTwo) {
  for (const std::vector<std::string>& args : {std::vector<std::string>{"trials", "--run", "999"},
                                               std::vector<std::string>{"summary", "--table", "2", "--run", "999"},
                                               std::vector<std::string>{"summary", "--table", "3", "--run", "999"},
                                               std::vector<std::string>{"export", "--run", "999"}}) {
    std::vector<std::string> with_db = args;
    with_db.insert(with_db.end(), {"--db", path_});
    const Outcome outcome = run_db(with_db);
    EXPECT_EQ(outcome.exit_code, kExitBadInput) << args[0] << ": " << outcome.out;
    EXPECT_NE(outcome.err.find("no run 999 (runs are 1..1"), std::string::npos) << args[0] << ": " << outcome.err;
    EXPECT_TRUE(outcome.out.empty()) << outcome.out;
  }
}

TEST_F(DbCli, PictureOutputIsCheckedBeforeTheQuery) {
  for (const char* output : {"noext", "out.svg", "out.gif"}) {
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"plot", "4"}, std::vector<std::string>{"grid", "--run", "1"},
          std::vector<std::string>{"timeline", "4"}}) {
      std::vector<std::string> with_db = args;
      // A missing database shows the output is checked first: its error would be "no such database file".
      with_db.insert(with_db.end(), {"-o", dir_.file(output), "--db", dir_.file("absent.db")});
      const Outcome outcome = run_db(with_db);
      EXPECT_EQ(outcome.exit_code, kExitBadInput) << args[0];
      EXPECT_NE(outcome.err.find("must end in .png, .jpg or .jpeg"), std::string::npos) << args[0] << outcome.err;
      EXPECT_FALSE(std::filesystem::exists(dir_.file(output)));
    }
  }
  const Outcome no_dir = run_db({"plot", "4", "-o", dir_.file("no/such/dir.png"), "--db", path_});
  EXPECT_NE(no_dir.err.find("no such directory"), std::string::npos) << no_dir.err;
}

// Every query leaves the directory as it found it: no -wal or -shm beside the database.
TEST_F(DbCli, QueriesLeaveNoWalOrShm) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"runs"}, std::vector<std::string>{"trials"}, std::vector<std::string>{"show", "1"},
        std::vector<std::string>{"summary", "--table", "3"}, std::vector<std::string>{"export"},
        std::vector<std::string>{"plot", "4", "-o", dir_.file("p.png")}}) {
    std::vector<std::string> with_db = args;
    with_db.insert(with_db.end(), {"--db", path_});
    EXPECT_EQ(run_db(with_db).exit_code, 0) << args[0];
    EXPECT_FALSE(std::filesystem::exists(path_ + "-wal")) << args[0];
    EXPECT_FALSE(std::filesystem::exists(path_ + "-shm")) << args[0];
  }
}

TEST_F(DbCli, BadDatabasesExitTwo) {
  const Outcome absent = run_db({"runs", "--db", dir_.file("absent.db")});
  EXPECT_EQ(absent.exit_code, kExitBadInput);
  EXPECT_NE(absent.err.find("no such database file"), std::string::npos) << absent.err;
  EXPECT_FALSE(std::filesystem::exists(dir_.file("absent.db")));
  const std::string notes = dir_.file("notes.txt");
  { std::ofstream(notes) << "hello\n"; }
  const Outcome not_db = run_db({"trials", "--db", notes});
  EXPECT_EQ(not_db.exit_code, kExitBadInput);
  EXPECT_NE(not_db.err.find("not a c2f trial database"), std::string::npos) << not_db.err;
  EXPECT_EQ(run_db({"migrate", "--db", path_}).exit_code, 0);
}

TEST_F(DbCli, CorruptedDatabaseExitsTwo) {
  // Overwrite everything after the first page (the header stays valid) with garbage.
  std::string bytes = db::testing::read_bytes(path_);
  ASSERT_GT(bytes.size(), 8192u);
  for (std::size_t i = 4096; i < bytes.size(); ++i) bytes[i] = static_cast<char>((i * 131) & 0xff);
  { std::ofstream(path_, std::ios::binary | std::ios::trunc) << bytes; }
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"trials"}, std::vector<std::string>{"runs"},
        std::vector<std::string>{"summary", "--table", "3"}, std::vector<std::string>{"show", "1"}}) {
    std::vector<std::string> with_db = args;
    with_db.insert(with_db.end(), {"--db", path_});
    const Outcome outcome = run_db(with_db);
    EXPECT_EQ(outcome.exit_code, kExitBadInput) << args[0] << ": " << outcome.out;
    EXPECT_FALSE(outcome.err.empty()) << args[0];
  }
}

}  // namespace
}  // namespace c2f::app
