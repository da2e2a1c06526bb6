#include <gtest/gtest.h>

#include "robot/mg400/safety.hpp"

namespace c2f::robot::mg400 {
namespace {

TEST(Mg400Safety, NamesTheLimit) {
  const SafetyLimits limits;
  EXPECT_EQ(limits.check_pose({0.30, 0.0, 0.15, 0.0}), "");
  EXPECT_EQ(limits.check_pose({0.512, 0.0, 0.15, 0.0}), "x = 512.0 mm is outside the workspace (x <= 440.0 mm)");
  EXPECT_EQ(limits.check_pose({0.30, 0.0, 0.01, 0.0}), "z = 10.0 mm is outside the workspace (z >= 65.0 mm)");
  EXPECT_NE(limits.check_pose({0.10, 0.0, 0.15, 0.0}).find("dead zone"), std::string::npos);
  EXPECT_NE(limits.check_pose({0.40, 0.40, 0.15, 0.0}).find("beyond the arm's reach"), std::string::npos);
  EXPECT_NE(limits.check_pose({0.30, 0.0, 0.15, 4.0}).find("r = "), std::string::npos);
}

TEST(Mg400Safety, PathThroughTheDeadZoneIsRefused) {
  const SafetyLimits limits;
  EXPECT_EQ(limits.check_segment({0.30, 0.10, 0.15, 0}, {0.30, -0.10, 0.15, 0}), "");
  EXPECT_NE(limits.check_segment({0.20, 0.15, 0.15, 0}, {-0.20, 0.15, 0.15, 0}).find("base axis"), std::string::npos);
}

TEST(Mg400Safety, Speed) {
  const SafetyLimits limits;
  EXPECT_EQ(limits.check_speed(0.05), "");
  EXPECT_EQ(limits.check_speed(0.2), "speed = 200.0 mm/s exceeds the limit (150.0 mm/s)");
  EXPECT_NE(limits.check_speed(0.0), "");
  EXPECT_NE(limits.check_speed(-1.0), "");
  SafetyLimits broken;
  broken.z_min_m = 1.0;
  EXPECT_NE(broken.validate(), "");
}

}  // namespace
}  // namespace c2f::robot::mg400
