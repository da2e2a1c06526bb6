// CoarseReach on round objects (issue 4): a sphere's silhouette is not a disc at a fixed height,
// so the node must measure the apple with the sphere model and still measure a cylinder (the can,
// the glass jar) with the disc model. Checked against the catalogue's ground truth, which the
// skill never sees.
#include <gtest/gtest.h>

#include <cstdio>

#include "geometry/units.hpp"
#include "skill_harness.hpp"

namespace c2f::nodes::testing {
namespace {

using bt::NodeStatus;
using geometry::deg_to_rad;
using geometry::m_to_mm;

struct RoundCase {
  const char* object;
  const char* look_from;
};

class CoarseReachRound : public ::testing::TestWithParam<RoundCase> {};

TEST_P(CoarseReachRound, ReportsTheCataloguesDiameterAndTheCentre) {
  SkillHarness h(kScene, {0.27, 0.05, deg_to_rad(10)}, 1, GetParam().object);
  h.load(std::string("<CoarseReach look_from=\"") + GetParam().look_from + "\"/>");
  ASSERT_EQ(h.run(), NodeStatus::kSuccess) << h.context().last_failure;
  const sim::ObjectSpec& spec = h.robot().world().object_spec(0);
  const auto pose = h.get<geometry::Pose2>("object_pose");
  const auto size = h.get<ObjectSize>("object_size");
  const double position_error_mm = m_to_mm((h.object_pose().position() - pose.position()).norm());
  std::printf(
      "[ measured ] %s from %s: length %.2f width %.2f height %.2f mm (faces %d), position error %.2f mm; "
      "catalogue diameter %.1f height %.1f mm\n",
      GetParam().object, GetParam().look_from, m_to_mm(size.length_m), m_to_mm(size.width_m), m_to_mm(size.height_m),
      size.faces, position_error_mm, m_to_mm(2 * spec.radius_m), m_to_mm(spec.height_m));
  EXPECT_EQ(size.faces, 0) << "a round outline has no face to push on";
  EXPECT_NEAR(m_to_mm(size.width_m), m_to_mm(2 * spec.radius_m), 2.0);
  EXPECT_NEAR(m_to_mm(size.length_m), m_to_mm(2 * spec.radius_m), 2.0);
  EXPECT_LT(position_error_mm, 2.0);
}

INSTANTIATE_TEST_SUITE_P(Objects, CoarseReachRound,
                         ::testing::Values(RoundCase{"apple", "300;0;250;0"}, RoundCase{"apple", "240;20;230;30"},
                                           RoundCase{"can", "300;0;250;0"}, RoundCase{"can", "240;20;230;30"},
                                           RoundCase{"glass_jar", "300;0;250;0"}),
                         [](const auto& info) {
                           return std::string(info.param.object) + "_" + std::to_string(info.index);
                         });

TEST(CoarseReachSphere, ItsTopIsItsDiameterAboveTheTable) {
  SkillHarness h(kScene, {0.27, 0.05, 0.0}, 1, "apple");
  h.load("<CoarseReach look_from=\"300;0;250;0\"/>");
  ASSERT_EQ(h.run(), NodeStatus::kSuccess) << h.context().last_failure;
  const auto size = h.get<ObjectSize>("object_size");
  EXPECT_NEAR(m_to_mm(size.height_m), m_to_mm(h.robot().world().object_spec(0).height_m), 2.0);
}

}  // namespace
}  // namespace c2f::nodes::testing
