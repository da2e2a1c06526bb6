// `c2f db export TRIAL --btlog FILE` read back by a reader written from BT.CPP's FileLogger2
// layout (btlog_reader.hpp), against the database's transitions; and `c2f tree --trial`.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <set>

#include "btlog_reader.hpp"
#include "cli_test_util.hpp"
#include "db/database.hpp"
#include "db/queries.hpp"

namespace c2f::app::testing {
namespace {

/// A database with one sim trial of trees/examples/hello.xml (a SubTree, a Repeat, a failing
/// action in a Fallback, a skipped node), made once for the tests below.
class LoggedTrial : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    db_ = (dir_->path() / "trials.db").string();
    const CommandResult r =
        run_c2f({"run", std::string(C2F_SOURCE_DIR) + "/trees/examples/hello.xml", "--backend", "sim", "--scene",
                 std::string(C2F_SOURCE_DIR) + "/sim/scenes/push_single.xml", "--db", db_});
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static std::int64_t trial_id() {
    auto database = db::Database::open(db_, db::OpenMode::kReadOnly);
    return db::list_trials(database).at(0).id;
  }
  static TempDir* dir_;
  static std::string db_;
};
TempDir* LoggedTrial::dir_ = nullptr;
std::string LoggedTrial::db_;

int status_code(const std::string& name) {
  static const std::map<std::string, int> codes{
      {"IDLE", 0}, {"RUNNING", 1}, {"SUCCESS", 2}, {"FAILURE", 3}, {"SKIPPED", 4}};
  return codes.at(name);
}

TEST_F(LoggedTrial, BtlogGivesTheDatabaseTransitionsAndATreeWithTheirUids) {
  const std::int64_t trial = trial_id();
  const std::string file = (dir_->path() / "trial.btlog").string();
  const CommandResult r = run_c2f({"db", "export", std::to_string(trial), "--btlog", file, "--db", db_});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string error;
  const auto log = groot::testing::read_btlog(groot::testing::read_file(file), error);
  ASSERT_TRUE(log) << error;

  auto database = db::Database::open(db_, db::OpenMode::kReadOnly);
  const auto rows = db::trial_transitions(database, trial);
  ASSERT_GT(rows.size(), 20u);
  ASSERT_EQ(log->transitions.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(log->transitions[i].uid, rows[i].uid) << i;
    EXPECT_EQ(log->transitions[i].status, status_code(rows[i].current)) << i;
    EXPECT_EQ(log->transitions[i].time_us, static_cast<std::uint64_t>(std::llround(rows[i].time_s * 1e6))) << i;
  }
  // The run's start, as recorded (to the second), and a tree where every node has a _uid.
  const auto run = db::list_runs(database).at(0);
  EXPECT_GT(log->first_timestamp_us, 1'700'000'000'000'000);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(log->xml.c_str()), tinyxml2::XML_SUCCESS);
  std::set<int> uids;
  int elements = 0;
  std::function<void(const tinyxml2::XMLElement*)> walk = [&](const tinyxml2::XMLElement* e) {
    for (const auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      ++elements;
      int uid = 0;
      EXPECT_EQ(c->QueryIntAttribute("_uid", &uid), tinyxml2::XML_SUCCESS) << c->Name();
      uids.insert(uid);
      walk(c);
    }
  };
  const auto* first = doc.RootElement()->FirstChildElement("BehaviorTree");
  for (const auto* b = first; b; b = b->NextSiblingElement("BehaviorTree")) {
    walk(b);
  }
  EXPECT_EQ(elements, 14);
  for (const auto& row : rows) EXPECT_EQ(uids.count(row.uid), 1u) << row.path;
}

TEST_F(LoggedTrial, BtlogBadInputExitsTwoAndWritesNothing) {
  const std::string trial = std::to_string(trial_id());
  const std::string wrong_ext = (dir_->path() / "trial.log").string();
  CommandResult r = run_c2f({"db", "export", trial, "--btlog", wrong_ext, "--db", db_});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(".btlog"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(wrong_ext));
  const std::string file = (dir_->path() / "none.btlog").string();
  r = run_c2f({"db", "export", "999", "--btlog", file, "--db", db_});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no trial 999"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(file));
  r = run_c2f({"db", "export", "--btlog", file, "--db", db_});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("TRIAL"), std::string::npos) << r.err;
}

TEST_F(LoggedTrial, TreePictureIsColouredByTheTrialsFinalStatuses) {
  const std::string svg = (dir_->path() / "hello.svg").string();
  const CommandResult r = run_c2f({"tree", std::string(C2F_SOURCE_DIR) + "/trees/examples/hello.xml", "-o", svg,
                                   "--trial", std::to_string(trial_id()), "--db", db_});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile(svg.c_str()), tinyxml2::XML_SUCCESS);
  std::map<std::string, std::string> status_by_title;
  int groups = 0;
  for (const auto* g = doc.RootElement()->FirstChildElement("g"); g; g = g->NextSiblingElement("g")) {
    status_by_title[g->FirstChildElement("text")->GetText()] = g->Attribute("data-status");
    ++groups;
  }
  EXPECT_EQ(groups, 14);
  EXPECT_EQ(status_by_title["Sequence \"hello\""], "SUCCESS");
  EXPECT_EQ(status_by_title["AlwaysFailure \"grasp\""], "FAILURE");
  EXPECT_EQ(status_by_title["Fallback \"place\""], "SUCCESS");
  EXPECT_EQ(status_by_title["AlwaysFailure \"skipped\""], "IDLE");  // skipped: never ticked into a status
  const std::string missing = (dir_->path() / "missing.svg").string();
  const CommandResult bad = run_c2f({"tree", std::string(C2F_SOURCE_DIR) + "/trees/examples/hello.xml", "-o", missing,
                                     "--trial", "999", "--db", db_});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("no trial 999"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(missing));
}

}  // namespace
}  // namespace c2f::app::testing
