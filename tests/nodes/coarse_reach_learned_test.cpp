// CoarseReach vision="learned" (docs/design.md §7): the closed loop on models f and g, driven by the
// node, must end with the object's pose from the bottleneck image; a bad models directory fails
// the skill with a reason naming the file. Checked against the simulator's ground truth, which
// the skill never sees.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "geometry/angles.hpp"
#include "geometry/units.hpp"
#include "skill_harness.hpp"

namespace c2f::nodes::testing {
namespace {

using bt::NodeStatus;
using geometry::deg_to_rad;
using geometry::m_to_mm;
using geometry::rad_to_deg;

struct LearnedCase {
  const char* object;
  /// Faces vision must report; the catalogue puts a face normal along the object's +x, so the
  /// reported orientation is the true yaw modulo 360° / faces.
  int faces;
  geometry::Pose2 object_pose;
  const char* look_from;
};

class CoarseReachLearned : public ::testing::TestWithParam<LearnedCase> {};

TEST_P(CoarseReachLearned, EndsWithThePoseWithin2mmAnd2deg) {
  const LearnedCase& c = GetParam();
  SkillHarness h(kScene, c.object_pose, 1, c.object);
  h.load(std::string("<CoarseReach vision=\"learned\" look_from=\"") + c.look_from + "\"/>");
  ASSERT_EQ(h.run(), NodeStatus::kSuccess) << h.context().last_failure;
  const auto pose = h.get<geometry::Pose2>("object_pose");
  const auto size = h.get<ObjectSize>("object_size");
  const geometry::Pose2 truth = h.object_pose();
  const double position_error_mm = m_to_mm((truth.position() - pose.position()).norm());
  const auto theta_error_rad =
      geometry::symmetric_angle_error(pose.theta_rad, truth.theta_rad, 2 * geometry::kPi / c.faces);
  ASSERT_TRUE(theta_error_rad.has_value());
  std::printf(
      "[ measured ] %s at %.1f;%.1f;%.1f from %s: position error %.2f mm, orientation error %.2f deg; "
      "size %.2f x %.2f x %.2f mm, faces %d\n",
      c.object, m_to_mm(truth.x_m), m_to_mm(truth.y_m), rad_to_deg(truth.theta_rad), c.look_from, position_error_mm,
      rad_to_deg(*theta_error_rad), m_to_mm(size.length_m), m_to_mm(size.width_m), m_to_mm(size.height_m), size.faces);
  EXPECT_LT(position_error_mm, 2.0);
  EXPECT_LT(std::abs(rad_to_deg(*theta_error_rad)), 2.0);
  EXPECT_EQ(size.faces, c.faces);
  // The loop ends on the bottleneck it measured: the flange above the object's centre on plane G
  // (g_clearance 90 mm above a 50 mm top), well below where it started looking from.
  const geometry::Pose4 ee = h.robot().end_effector_pose();
  std::printf("[ measured ] end effector %.1f;%.1f;%.1f;%.1f after %d ticks\n", m_to_mm(ee.x_m), m_to_mm(ee.y_m),
              m_to_mm(ee.z_m), rad_to_deg(ee.r_rad), h.ticks());
  EXPECT_LT(m_to_mm(std::hypot(ee.x_m - truth.x_m, ee.y_m - truth.y_m)), 3.0);
  EXPECT_NEAR(m_to_mm(ee.z_m), 140.0, 10.0);
}

INSTANTIATE_TEST_SUITE_P(Objects, CoarseReachLearned,
                         ::testing::Values(LearnedCase{"cuboid", 4, {0.27, 0.05, deg_to_rad(10)}, "300;0;250;0"},
                                           LearnedCase{"cuboid", 4, {0.32, -0.04, deg_to_rad(-35)}, "300;-20;260;40"},
                                           LearnedCase{"hexagon", 6, {0.27, 0.05, deg_to_rad(10)}, "300;0;250;0"},
                                           LearnedCase{"hexagon", 6, {0.32, -0.04, deg_to_rad(-35)}, "300;-20;260;40"}),
                         [](const auto& info) {
                           return std::string(info.param.object) + "_" + std::to_string(info.index);
                         });

/// Runs CoarseReach vision="learned" with models from `models_dir`; returns the failure reason
/// (empty when it did not fail).
std::string failure_with_models(const std::string& models_dir) {
  SkillHarness h(kScene, {0.30, 0.0, 0.0});
  h.context().models_dir = models_dir;
  h.load("<CoarseReach vision=\"learned\" look_from=\"300;0;250;0\"/>");
  if (h.run() != NodeStatus::kFailure) return {};
  return h.context().last_failure;
}

TEST(CoarseReachLearnedModels, AMissingModelFailsNamingTheFile) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "c2f_no_coarse_models";
  std::filesystem::create_directories(dir);
  std::filesystem::remove(dir / "coarse_f.yml");
  const std::string reason = failure_with_models(dir.string());
  EXPECT_NE(reason.find((dir / "coarse_f.yml").string()), std::string::npos) << reason;
}

TEST(CoarseReachLearnedModels, ACorruptModelFailsNamingTheFile) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "c2f_corrupt_coarse_g";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(source_path("models/coarse_f.yml"), dir / "coarse_f.yml",
                             std::filesystem::copy_options::overwrite_existing);
  std::ofstream(dir / "coarse_g.yml") << "%YAML:1.0\nkind: coarse_g\nmlp: [not, a, network\n";
  const std::string reason = failure_with_models(dir.string());
  EXPECT_NE(reason.find((dir / "coarse_g.yml").string()), std::string::npos) << reason;
  EXPECT_EQ(reason.find("coarse_f.yml"), std::string::npos) << "f is valid: " << reason;
}

}  // namespace
}  // namespace c2f::nodes::testing
