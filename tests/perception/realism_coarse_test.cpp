// Coarse localisation under the simulator's realism model (sim/realism.hpp): each camera-side
// error source on its own changes what the closed coarse loop (coarse_reach.hpp) measures.
#include <gtest/gtest.h>

#include <cmath>

#include "perception/coarse_model.hpp"
#include "perception/coarse_reach.hpp"
#include "sim/sim_robot.hpp"

using namespace c2f;

namespace {

struct CoarseRun {
  bool ok = false;
  double error_mm = 0;                   ///< estimated vs true centre
  std::vector<geometry::Pose4> targets;  ///< the loop's trajectory
};

/// The coarse loop above the cuboid at (300, 20) mm, started 30 mm off, with `overrides` on the
/// ideal profile (XML names and units).
CoarseRun coarse_run(const std::vector<std::pair<std::string, double>>& overrides, std::uint64_t seed) {
  static const perception::CoarseModel f =
      perception::CoarseModel::load(C2F_SOURCE_DIR "/models/coarse_f.yml", perception::kCoarseModelKindF);
  static const perception::CoarseModel g =
      perception::CoarseModel::load(C2F_SOURCE_DIR "/models/coarse_g.yml", perception::kCoarseModelKindG);
  sim::Scene scene = sim::load_scene(C2F_SOURCE_DIR "/sim/scenes/push_single.xml");
  scene.realism_overrides = overrides;
  sim::set_realism_profile(scene, sim::RealismProfile::kIdeal);
  const sim::ObjectSpec spec = *scene.catalogue.find("cuboid");
  const geometry::Pose2 pose{0.30, 0.02, 0.3};
  sim::SimRobot robot(scene, {sim::PlacedObject{spec.name, spec, pose}}, seed);
  EXPECT_TRUE(robot.reset_end_effector({0.33, 0.0, 0.26, 0.2}));
  perception::CoarseReachParams params;
  const auto& meta = g.regressor().metadata();
  if (const auto it = meta.find("pixel_growth_px"); it != meta.end()) params.pixel_growth_px = it->second;
  perception::CoarseReachPlanner planner(f, g, params);
  CoarseRun run;
  for (int i = 0; i < params.max_f_steps + params.max_g_steps + 4; ++i) {
    const perception::CoarseStep step =
        planner.step(robot.camera_image(), robot.camera_calibration(), robot.end_effector_pose());
    if (step.phase == perception::CoarsePhase::kFailed) return run;
    run.targets.push_back(step.target);
    if (step.phase == perception::CoarsePhase::kDone) break;
    if (!robot.move_linear(step.target, 0.2)) return run;
    robot.wait_until_still(10.0);
  }
  if (!planner.result()) return run;
  const geometry::Pose2 truth = robot.world().object_pose(0);
  const geometry::Pose2 est = planner.result()->object.pose;
  run.ok = true;
  run.error_mm = 1e3 * std::hypot(est.x_m - truth.x_m, est.y_m - truth.y_m);
  return run;
}

double mean_error_mm(const std::vector<std::pair<std::string, double>>& overrides) {
  double sum = 0;
  const int n = 6;
  for (int seed = 1; seed <= n; ++seed) {
    const CoarseRun r = coarse_run(overrides, static_cast<std::uint64_t>(seed));
    EXPECT_TRUE(r.ok) << "seed " << seed;
    sum += r.error_mm;
  }
  return sum / n;
}

}  // namespace

TEST(RealismCoarse, HandEyeErrorRaisesTheCoarseError) {
  const double ideal = mean_error_mm({});
  const double hand_eye = mean_error_mm({{"hand_eye_mm", 2}});
  EXPECT_LT(ideal, 0.5);
  // Three axes of sigma 2 mm: the planar error is about 2.5 mm on average (the z part barely matters).
  EXPECT_GT(hand_eye, ideal + 1.0) << "ideal " << ideal << " mm, hand-eye 2 mm: " << hand_eye << " mm";
}

TEST(RealismCoarse, CameraLatencyChangesTheCoarseReachTrajectory) {
  const CoarseRun now = coarse_run({}, 1);
  const CoarseRun late = coarse_run({{"camera_latency_ms", 100}}, 1);
  ASSERT_FALSE(now.targets.empty());
  ASSERT_FALSE(late.targets.empty());
  // The first image is of the still arm, so the first target agrees; later ones do not.
  EXPECT_EQ(late.targets.front(), now.targets.front());
  bool differs = late.targets.size() != now.targets.size();
  for (std::size_t i = 0; i < std::min(now.targets.size(), late.targets.size()); ++i)
    differs = differs || !(late.targets[i] == now.targets[i]);
  EXPECT_TRUE(differs);
}

TEST(RealismCoarse, IntrinsicsErrorsMoveTheEstimate) {
  const double ideal = coarse_run({}, 2).error_mm;
  for (const auto& [name, value] :
       std::vector<std::pair<std::string, double>>{{"principal_px", 6}, {"focal_pct", 3}, {"arm_bias_mm", 2}}) {
    const CoarseRun r = coarse_run({{name, value}}, 2);
    ASSERT_TRUE(r.ok) << name;
    EXPECT_NE(r.error_mm, ideal) << name;
  }
}
