#include "control/sensor_twist.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "geometry/units.hpp"

using namespace c2f::control;
using c2f::geometry::kPi;
using c2f::geometry::Pose4;

namespace {

/// The flange pose after holding `v` for `t_s` from `X` (the kinematic arm's velocity mode
/// without its acceleration ramp).
Pose4 hold(const Pose4& X, const FlangeTwist& v, double t_s) {
  return {X.x_m + v.vx_m_s * t_s, X.y_m + v.vy_m_s * t_s, X.z_m + v.vz_m_s * t_s, X.r_rad + v.wr_rad_s * t_s};
}

}  // namespace

TEST(FractionOfMove, ClampsThenScalesEveryComponent) {
  const SensorMove m =
      fraction_of_move({0.006, -0.003, 0.001, 0.2},
                       {.forward_m = 0.004, .normal_m = 0.002, .lateral_m = 0.002, .yaw_rad = 0.12}, 0.4);
  EXPECT_NEAR(m.forward_m, 0.0016, 1e-15);
  EXPECT_NEAR(m.normal_m, -0.0008, 1e-15);
  EXPECT_NEAR(m.lateral_m, 0.0004, 1e-15);
  EXPECT_NEAR(m.yaw_rad, 0.048, 1e-15);
}

TEST(FlangeTwist, AForwardMoveIsAVelocityAlongTheHeading) {
  const Pose4 ee{0.3, -0.05, 0.07, kPi / 6};
  const Eigen::Vector2d p_FS{0.06, 0.0};
  const FlangeTwist v = flange_twist_for_move(ee, p_FS, {0.003, 0.0005, 0, 0}, {}, 0.1);
  EXPECT_NEAR(v.vx_m_s, 0.035 * std::cos(kPi / 6), 1e-12);
  EXPECT_NEAR(v.vy_m_s, 0.035 * std::sin(kPi / 6), 1e-12);
  EXPECT_DOUBLE_EQ(v.vz_m_s, 0.0);
  EXPECT_DOUBLE_EQ(v.wr_rad_s, 0.0);
}

TEST(FlangeTwist, HeldForThePeriodItEndsWhereTheDiscreteMoveEnds) {
  const Pose4 ee{0.28, 0.04, 0.07, -2.9};
  const Eigen::Vector2d p_FS{0.055, 0.004};
  const SensorMove move{0.003, -0.0007, 0.0015, 0.05};
  const SensorMoveClamps clamps{.forward_m = 0.004, .normal_m = 0.002, .lateral_m = 0.001, .yaw_rad = 0.03};
  for (const double period_s : {0.02, 0.1, 0.35}) {
    const Pose4 end = hold(ee, flange_twist_for_move(ee, p_FS, move, clamps, period_s), period_s);
    const Pose4 discrete = compose_sensor_move(ee, p_FS, move, clamps);
    EXPECT_NEAR(end.x_m, discrete.x_m, 1e-12) << period_s;
    EXPECT_NEAR(end.y_m, discrete.y_m, 1e-12) << period_s;
    EXPECT_DOUBLE_EQ(end.z_m, ee.z_m) << period_s;
    EXPECT_NEAR(end.r_rad, discrete.r_rad, 1e-12) << period_s;
  }
}

TEST(FlangeTwist, APureYawKeepsTheDomeCentreAtTheEndOfThePeriod) {
  const Pose4 ee{0.3, 0.0, 0.07, 0.0};
  const Eigen::Vector2d p_FS{0.05, 0.0};
  const FlangeTwist v = flange_twist_for_move(ee, p_FS, {0, 0, 0, 0.1}, {}, 0.1);
  EXPECT_NEAR(v.wr_rad_s, 1.0, 1e-12);
  // The flange swings behind the dome: it moves, the dome's centre returns to where it was.
  EXPECT_GT(std::hypot(v.vx_m_s, v.vy_m_s), 0.04);
  const c2f::geometry::Pose2 sensor = sensor_pose(hold(ee, v, 0.1), p_FS);
  EXPECT_NEAR(sensor.x_m, 0.35, 1e-12);
  EXPECT_NEAR(sensor.y_m, 0.0, 1e-12);
}

TEST(FlangeTwist, RejectsAPeriodThatIsNotPositive) {
  const Pose4 ee{0.3, 0.0, 0.07, 0.0};
  for (const double period_s :
       {0.0, -0.1, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(flange_twist_for_move(ee, {0.05, 0}, {0.003, 0, 0, 0}, {}, period_s), std::invalid_argument)
        << period_s;
  }
}

TEST(SensorMoveBetween, ReadsTheDisplacementInTheStartingSensorFrame) {
  // Heading +y: the sensor's left (+y_S) is table -x.
  const Pose4 from{0.2, 0.1, 0.07, kPi / 2};
  const Pose4 to{0.198, 0.105, 0.07, kPi / 2};
  const SensorMove m = sensor_move_between(from, to, {0.05, 0});
  EXPECT_NEAR(m.forward_m, 0.005, 1e-12);
  EXPECT_NEAR(m.lateral_m, 0.002, 1e-12);
  EXPECT_DOUBLE_EQ(m.normal_m, 0.0);
  EXPECT_NEAR(m.yaw_rad, 0.0, 1e-12);
}

TEST(SensorMoveBetween, InvertsComposeSensorMove) {
  const Eigen::Vector2d p_FS{0.055, -0.003};
  const Pose4 from{0.31, -0.07, 0.07, 3.1};
  for (const SensorMove& move :
       {SensorMove{0.003, 0.001, -0.002, 0.0}, SensorMove{-0.006, 0, 0.0015, -0.12}, SensorMove{0.0, 0.0, 0.0, 0.4}}) {
    const Pose4 to = compose_sensor_move(from, p_FS, move, {});
    const SensorMove m = sensor_move_between(from, to, p_FS);
    EXPECT_NEAR(m.forward_m, move.forward_m + move.normal_m, 1e-12);
    EXPECT_NEAR(m.lateral_m, move.lateral_m, 1e-12);
    EXPECT_NEAR(m.yaw_rad, move.yaw_rad, 1e-12);
  }
}

TEST(SensorMoveBetween, PartOfAPeriodMovesThatPartOfTheStep) {
  // What the continuous pusher books as the lateral move when it reads before or after the
  // period is up: without yaw the twist covers the move proportionally to the time held.
  const Pose4 ee{0.3, 0.02, 0.07, 0.4};
  const Eigen::Vector2d p_FS{0.05, 0.0};
  const FlangeTwist v = flange_twist_for_move(ee, p_FS, {0.003, 0, 0.0012, 0}, {}, 0.1);
  for (const double t_s : {0.02, 0.06, 0.12}) {
    const SensorMove m = sensor_move_between(ee, hold(ee, v, t_s), p_FS);
    EXPECT_NEAR(m.lateral_m, 0.0012 * t_s / 0.1, 1e-12) << t_s;
    EXPECT_NEAR(m.forward_m, 0.003 * t_s / 0.1, 1e-12) << t_s;
  }
}
