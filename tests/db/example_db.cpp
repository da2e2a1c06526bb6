#include "example_db.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <fstream>
#include <optional>
#include <sstream>

#include <gtest/gtest.h>

namespace c2f::db::testing {

ScratchDir::ScratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string name = info ? fmt::format("{}_{}", info->test_suite_name(), info->name()) : std::string("no_test");
  path_ = std::filesystem::temp_directory_path() / fmt::format("c2f_db_test_{}_{}", ::getpid(), name);
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code error;
  std::filesystem::permissions(path_, std::filesystem::perms::owner_all, error);
  for (const auto& entry : std::filesystem::directory_iterator(path_, error)) {
    std::filesystem::permissions(entry.path(), std::filesystem::perms::owner_all, error);
  }
  std::filesystem::remove_all(path_, error);
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

namespace {

// Signed final errors (x, y, theta) per (object, method): chosen so the absolute values give
// round means and standard deviations.
//   cuboid single |x| = 4, 6, 8 (mean 6, std 2);   |y| = 3, 5, 7 (mean 5, std 2)
//   cuboid multi  |x| = 1, 2, 3 (mean 2, std 1);   |y| = 1, 1, 4 (mean 2, std √3)
//   hexagon single |x| = 5, 5, 8 (mean 6, std √3); |y| = 2, 4, 6 (mean 4, std 2)
//   hexagon multi  |x| = 2, 3, 4 (mean 3, std 1);  |y| = 1, 2, 3 (mean 2, std 1)
// theta: single none (N/A); multi |θ| = 1, 2, 3.
struct ExampleTrial {
  const char* object;
  const char* method;
  double ex, ey;
  std::optional<double> etheta;
};
const ExampleTrial kTrials[] = {
    {"cuboid", "single", 4, -3, std::nullopt}, {"cuboid", "single", -6, 5, std::nullopt},
    {"cuboid", "single", 8, -7, std::nullopt}, {"cuboid", "multi", 1, 1, 1.0},
    {"cuboid", "multi", -2, -1, -2.0},         {"cuboid", "multi", 3, 4, 3.0},
    {"hexagon", "single", 5, 2, std::nullopt}, {"hexagon", "single", -5, -4, std::nullopt},
    {"hexagon", "single", 8, 6, std::nullopt}, {"hexagon", "multi", 2, 1, -1.0},
    {"hexagon", "multi", 3, -2, 2.0},          {"hexagon", "multi", -4, 3, 3.0},
};

}  // namespace

std::int64_t write_example_run(Database& database) {
  RunInfo run;
  run.command = "c2f experiment fine --trials 3";
  run.tree_file = "trees/multi_stage.xml";
  run.tree_xml = "<root BTCPP_format=\"4\"/>";
  run.scene_file = "sim/scenes/fine.xml";
  run.backend = "sim";
  run.seed = 7;
  run.started_at = "2026-12-12T07:00:00Z";
  TrialLogger logger(database, run);
  int index = 0;
  for (const ExampleTrial& example : kTrials) {
    TrialInfo info;
    info.trial_index = index;
    info.method = example.method;
    info.object = example.object;
    info.position_index = index % 3;
    info.orientation_index = 0;
    info.seed = 100 + index;
    info.outline_mm = {{-20, -15}, {20, -15}, {20, 15}, {-20, 15}};
    info.initial = PlanarPoseMm{0.0, 0.0, 10.0};
    info.target = PlanarPoseMm{100.0, 50.0, 0.0};
    logger.begin_trial(info);
    for (int k = 0; k < 4; ++k) {
      logger.log_transition({0.5 * k, static_cast<std::uint16_t>(k % 2), k % 2 ? "Main/PushStage1" : "Main",
                             k % 2 ? "PushStage1" : "Sequence", k < 2 ? "IDLE" : "RUNNING",
                             k < 2 ? "RUNNING" : "SUCCESS"});
    }
    for (int k = 0; k < 6; ++k) {
      Sample sample;
      sample.time_s = 0.5 * k;
      sample.ee_x_mm = -30.0 + 20.0 * k;
      sample.ee_y_mm = 10.0 * k;
      sample.ee_z_mm = 20.0;
      sample.object = PlanarPoseMm{20.0 * k, 10.0 * k, 10.0 - 2.0 * k};
      sample.stage = 1 + k / 2;
      sample.contact_depth_mm = 3.0;
      sample.contact_angle_deg = 0.5 * k;
      logger.log_sample(sample);
    }
    Localisation localisation;
    localisation.kind = "coarse";
    localisation.estimate_x_mm = 1.0 + 0.5 * (index % 3);  // |error x| = 1, 1.5, 2
    localisation.estimate_y_mm = -1.0;                     // |error y| = 1
    localisation.estimate_theta_deg = 12.0;
    localisation.truth = PlanarPoseMm{0.0, 0.0, 10.0};
    localisation.error_theta_deg = 2.0;
    logger.log_localisation(localisation);
    SkillEvent event;
    event.path = "Main/PushStage1";
    event.skill = "PushStage1";
    event.stage = 1;
    event.start_time_s = 0.5;
    event.end_time_s = 1.5;
    event.result = "success";
    logger.log_skill_event(event);
    TrialResult result;
    result.final_pose = PlanarPoseMm{100.0 + example.ex, 50.0 + example.ey, example.etheta.value_or(0.0)};
    result.error_x_mm = example.ex;
    result.error_y_mm = example.ey;
    result.error_theta_deg = example.etheta;
    result.status = index == 2 ? TrialStatus::kFailure : TrialStatus::kSuccess;
    result.reason = index == 2 ? "lost contact" : "";
    result.sim_time_s = 3.0;
    result.wall_time_s = 0.01;
    result.ticks = 150;
    result.pushes = 40;
    logger.end_trial(result);
    ++index;
  }
  logger.finish_run();
  return logger.run_id();
}

void log_counted_trial(TrialLogger& logger, int trial_index, int transitions, int samples) {
  TrialInfo info;
  info.trial_index = trial_index;
  info.method = "multi";
  info.object = "cuboid";
  logger.begin_trial(info);
  for (int k = 0; k < transitions; ++k) {
    logger.log_transition({0.02 * k, static_cast<std::uint16_t>(k % 7), fmt::format("Main/Node{}", k % 7), "Action",
                           "RUNNING", "SUCCESS"});
  }
  for (int k = 0; k < samples; ++k) {
    Sample sample;
    sample.time_s = 0.02 * k;
    sample.stage = 1;
    logger.log_sample(sample);
  }
  TrialResult result;
  result.ticks = transitions;
  result.pushes = samples;
  logger.end_trial(result);
}

void write_example_shard(const std::string& path, int k, int n, const ShardOptions& o) {
  auto database = Database::open(path, OpenMode::kReadWrite);
  const std::int64_t run = write_example_run(database);
  database.execute(fmt::format("DELETE FROM trials WHERE run_id = {} AND trial_index % {} != {}", run, n, k - 1));
  Statement update = database.prepare(
      "UPDATE runs SET shard_index = ?1, shard_count = ?2, sweep_command = ?3, trees_hash = ?4, command = ?5, "
      "status = ?6, version = COALESCE(?7, version) WHERE id = ?8");
  update.bind(1, k).bind(2, n).bind(3, o.sweep).bind(4, o.trees);
  update.bind(5, fmt::format("{} --shard {}/{}", o.sweep, k, n));
  update.bind(6, o.status).bind(7, o.version.empty() ? std::nullopt : std::optional(o.version)).bind(8, run).run();
}

}  // namespace c2f::db::testing
