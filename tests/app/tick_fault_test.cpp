// An exception thrown while ticking is a `fault` trial on every path that runs a trial: `c2f run
// --backend sim`, `c2f run --backend mg400` (against the fake controller) and each trial of
// `c2f experiment`. The tree runs three RUNNING ticks, then its Script throws on tick 4.
#include <gtest/gtest.h>

#include <string>

#include "app/experiment/trial_runner.hpp"
#include "app/mg400_backend.hpp"
#include "app/sim_backend.hpp"
#include "db/database.hpp"
#include "example_db.hpp"
#include "fake_mg400.hpp"
#include "sim/scene.hpp"

namespace c2f::app {
namespace {

constexpr const char* kThrowingTree =
    "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\"><BehaviorTree ID=\"Main\"><Sequence>"
    "<Scripted statuses=\"RUNNING;RUNNING;RUNNING;SUCCESS\"/><Script code=\"y := missing\"/>"
    "</Sequence></BehaviorTree></root>\n";

const std::string kScene = std::string(C2F_SOURCE_DIR) + "/sim/scenes/push_single.xml";

struct TrialRow {
  std::string status, reason;
  std::int64_t ticks = 0;
};

/// The one trial row of the database at `path`.
TrialRow only_trial(const std::string& path) {
  auto database = db::Database::open(path, db::OpenMode::kReadOnly);
  db::Statement q = database.prepare("SELECT status, reason, ticks FROM trials");
  EXPECT_TRUE(q.step());
  TrialRow row{q.column_text(0), q.column_text(1), q.column_int(2)};
  EXPECT_FALSE(q.step()) << "more than one trial";
  return row;
}

std::string write_tree(const db::testing::ScratchDir& dir) {
  const std::string path = dir.file("throws.xml");
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fputs(kThrowingTree, f);
  std::fclose(f);
  return path;
}

RunRequest request(const std::string& tree) {
  RunRequest req;
  req.tree_file = tree;
  req.json = true;
  req.command_line = "c2f run " + tree;
  return req;
}

TEST(TickFault, SimRunLogsAFault) {
  db::testing::ScratchDir dir;
  SimRunOptions o;
  o.scene_file = kScene;
  o.db_file = dir.file("sim.db");
  ::testing::internal::CaptureStdout();
  const int code = run_sim(request(write_tree(dir)), o);
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(code, 1) << out;
  const TrialRow row = only_trial(o.db_file);
  EXPECT_EQ(row.status, "fault");
  EXPECT_NE(row.reason.find("error while ticking"), std::string::npos) << row.reason;
  EXPECT_EQ(row.ticks, 4);
}

TEST(TickFault, Mg400RunLogsAFault) {
  db::testing::ScratchDir dir;
  robot::mg400::testing::FakeMg400 fake;
  Mg400RunOptions o;
  o.endpoint = {"127.0.0.1", fake.dashboard_port(), fake.motion_port(), fake.feedback_port()};
  o.table_z_mm = 0;
  SimRunOptions dbo;
  dbo.db_file = dir.file("mg400.db");
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  const int code = run_mg400(request(write_tree(dir)), o, dbo);
  const std::string out = ::testing::internal::GetCapturedStdout();
  (void)::testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, 1) << out;
  EXPECT_NE(out.find("\"trial_status\":\"fault\""), std::string::npos) << out;
  const TrialRow row = only_trial(dbo.db_file);
  EXPECT_EQ(row.status, "fault");
  EXPECT_NE(row.reason.find("error while ticking"), std::string::npos) << row.reason;
  EXPECT_EQ(row.ticks, 4);
}

TEST(TickFault, ExperimentTrialIsAFault) {
  experiment::TrialSetup setup;
  setup.tree_xml = kThrowingTree;
  setup.tree_source = "throws.xml";
  setup.has_target = false;
  experiment::TrialSpec spec;
  spec.object = "cuboid";
  spec.method = "multi";
  spec.seed = 7;
  const experiment::TrialOutcome out = experiment::run_trial(spec, sim::load_scene(kScene), setup);
  EXPECT_EQ(out.result.status, db::TrialStatus::kFault);
  EXPECT_EQ(out.result.reason.rfind("error while ticking: ", 0), 0u) << out.result.reason;
  EXPECT_EQ(out.result.ticks, 4);
  EXPECT_NEAR(out.result.sim_time_s, 0.06, 1e-9);
}

}  // namespace
}  // namespace c2f::app
