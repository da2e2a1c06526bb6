#include <gtest/gtest.h>

#include <cmath>

#include "sim/arm.hpp"

namespace c2f::sim {
namespace {

using geometry::Pose4;

double distance_mm(const Pose4& a, const Pose4& b) { return (a.position() - b.position()).norm() * 1e3; }

TEST(Trapezoid, ReachesTheDistanceWithinLimits) {
  for (double d : {0.001, 0.05, 0.3}) {
    const Trapezoid t = Trapezoid::plan(d, 0.2, 1.0);
    EXPECT_NEAR(t.position(t.duration()), d, 1e-12);
    double prev = 0;
    for (double s = 0; s <= t.duration(); s += 1e-3) {
      EXPECT_LE(t.velocity(s), 0.2 + 1e-12);
      EXPECT_GE(t.position(s), prev - 1e-15);
      prev = t.position(s);
    }
  }
}

TEST(Arm, LinearMoveReachesTargetInTheProfilesTime) {
  ArmSpec spec;
  Arm arm(spec, {0.30, 0.0, 0.20, 0.0});
  const Pose4 target{0.35, 0.08, 0.12, 0.5};
  ASSERT_TRUE(arm.move_linear(target, 0.1, 0.0));
  const double T = arm.move_end_time_s();
  EXPECT_GT(T, 0.0);
  // Half way through, the arm is between the ends and still moving, on the straight line.
  arm.update(T / 2);
  EXPECT_TRUE(arm.is_moving());
  const Eigen::Vector3d a(0.30, 0, 0.20), b = target.position();
  const Eigen::Vector3d p = arm.pose().position();
  EXPECT_LT(((p - a).cross(b - a)).norm() / (b - a).norm(), 1e-9);
  double t = T / 2;
  while (t < T) {
    t = std::min(T, t + 1e-3);
    arm.update(t);
  }
  EXPECT_FALSE(arm.is_moving());
  EXPECT_LT(distance_mm(arm.pose(), target), 0.05);
  EXPECT_NEAR(arm.pose().r_rad, target.r_rad, 1e-9);
  // The profile respects the speed limit: 0.1 m/s over ~0.12 m takes at least 1.2 s.
  EXPECT_GE(T, (b - a).norm() / 0.1);
}

TEST(Arm, RefusesWorkspaceViolationsNamingTheLimit) {
  Arm arm(ArmSpec{}, {0.30, 0.0, 0.20, 0.0});
  auto r = arm.move_linear({0.50, 0.0, 0.20, 0.0}, 0.1, 0);
  EXPECT_FALSE(r);
  EXPECT_NE(r.reason.find("radius <= 440 mm"), std::string::npos) << r.reason;
  r = arm.move_linear({0.30, 0.0, 0.01, 0.0}, 0.1, 0);
  EXPECT_FALSE(r);
  EXPECT_NE(r.reason.find("z >= 65 mm"), std::string::npos) << r.reason;
  r = arm.move_linear({0.30, 0.0, 0.50, 0.0}, 0.1, 0);
  EXPECT_NE(r.reason.find("z <= 350 mm"), std::string::npos) << r.reason;
  r = arm.move_linear({0.30, 0.0, 0.20, 4.0}, 0.1, 0);
  EXPECT_NE(r.reason.find("deg"), std::string::npos) << r.reason;
  r = arm.move_linear({0.10, 0.0, 0.20, 0.0}, 0.1, 0);
  EXPECT_NE(r.reason.find("radius >= 170 mm"), std::string::npos) << r.reason;
  // Both ends reachable, but the straight line passes too close to the base.
  Arm side(ArmSpec{}, {0.0, 0.30, 0.20, 0.0});
  r = side.move_linear({0.0, -0.30, 0.20, 0.0}, 0.1, 0);
  EXPECT_FALSE(r);
  EXPECT_NE(r.reason.find("path passes"), std::string::npos) << r.reason;
  r = arm.move_linear({0.35, 0.0, 0.20, 0.0}, 0.0, 0);
  EXPECT_FALSE(r);
  // Refused moves leave the arm where it was, not moving.
  EXPECT_FALSE(arm.is_moving());
  EXPECT_DOUBLE_EQ(arm.pose().x_m, 0.30);
}

TEST(Arm, VelocityModeHoldsTheTwistAndStopsAtTheBoundary) {
  ArmSpec spec;
  Arm arm(spec, {0.30, 0.0, 0.20, 0.0});
  ASSERT_TRUE(arm.move_velocity({0.05, 0, 0, 0}, 0));
  double t = 0;
  for (int i = 0; i < 1000; ++i) arm.update(t += 1e-3);
  // Ramps to 0.05 m/s in 0.05 / 1.5 s, then cruises: ~ 0.05 * (1 - 0.0167) m in 1 s.
  EXPECT_NEAR(arm.pose().x_m - 0.30, 0.05 * (1.0 - 0.05 / spec.max_accel_m_s2 / 2), 1e-4);
  EXPECT_TRUE(arm.is_moving());
  arm.stop(t);
  for (int i = 0; i < 100; ++i) arm.update(t += 1e-3);
  EXPECT_FALSE(arm.is_moving());
  const double stopped_x = arm.pose().x_m;
  arm.update(t += 1.0);
  EXPECT_DOUBLE_EQ(arm.pose().x_m, stopped_x);
  // Driving outward ends at the boundary with a reason.
  ASSERT_TRUE(arm.move_velocity({0.2, 0, 0, 0}, t));
  for (int i = 0; i < 3000 && arm.is_moving(); ++i) arm.update(t += 1e-3);
  EXPECT_FALSE(arm.is_moving());
  EXPECT_LE(std::hypot(arm.pose().x_m, arm.pose().y_m), 0.44);
  EXPECT_NE(arm.last_fault().find("radius <= 440 mm"), std::string::npos) << arm.last_fault();
}

}  // namespace
}  // namespace c2f::sim
