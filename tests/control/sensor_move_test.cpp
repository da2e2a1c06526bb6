#include "control/sensor_move.hpp"

#include <gtest/gtest.h>

#include "geometry/units.hpp"

using namespace c2f::control;
using c2f::geometry::kPi;
using c2f::geometry::Pose4;

TEST(SensorMove, ClampsEachComponent) {
  const SensorMove m = clamp_move({0.01, -0.02, 0.03, -1.0}, {0.005, 0.001, 0.002, 0.1});
  EXPECT_DOUBLE_EQ(m.forward_m, 0.005);
  EXPECT_DOUBLE_EQ(m.normal_m, -0.001);
  EXPECT_DOUBLE_EQ(m.lateral_m, 0.002);
  EXPECT_DOUBLE_EQ(m.yaw_rad, -0.1);
}

TEST(SensorMove, TranslatesInTheSensorFrame) {
  // Heading +y; the sensor sits 0.05 m ahead of the flange.
  const Pose4 ee{0.2, 0.1, 0.03, kPi / 2};
  const Eigen::Vector2d p_FS{0.05, 0};
  const Pose4 next = compose_sensor_move(ee, p_FS, {0.004, 0.001, 0.002, 0}, {});
  EXPECT_NEAR(next.x_m, 0.2 - 0.002, 1e-12);  // lateral (+y_S) is table -x here
  EXPECT_NEAR(next.y_m, 0.1 + 0.005, 1e-12);
  EXPECT_DOUBLE_EQ(next.z_m, 0.03);
  EXPECT_NEAR(next.r_rad, kPi / 2, 1e-12);
}

TEST(SensorMove, YawsAboutTheDomeCentre) {
  const Pose4 ee{0.0, 0.0, 0.03, 0.0};
  const Eigen::Vector2d p_FS{0.05, 0};
  const Pose4 next = compose_sensor_move(ee, p_FS, {0, 0, 0, kPi / 2}, {});
  // The dome centre stays at (0.05, 0); the flange swings behind it.
  const c2f::geometry::Pose2 sensor = sensor_pose(next, p_FS);
  EXPECT_NEAR(sensor.x_m, 0.05, 1e-12);
  EXPECT_NEAR(sensor.y_m, 0.0, 1e-12);
  EXPECT_NEAR(next.x_m, 0.05, 1e-12);
  EXPECT_NEAR(next.y_m, -0.05, 1e-12);
  EXPECT_NEAR(next.r_rad, kPi / 2, 1e-12);
}

TEST(SensorMove, RotationIsNotWrapped) {
  const Pose4 ee{0, 0, 0, 3.1};
  EXPECT_NEAR(compose_sensor_move(ee, {0, 0}, {0, 0, 0, 0.1}, {}).r_rad, 3.2, 1e-12);
}

TEST(SensorMove, AppliesClampsBeforeComposing) {
  const Pose4 next =
      compose_sensor_move({0, 0, 0, 0}, {0, 0}, {0.1, 0, 0.1, 0}, {.forward_m = 0.002, .lateral_m = 0.001});
  EXPECT_NEAR(next.x_m, 0.002, 1e-12);
  EXPECT_NEAR(next.y_m, 0.001, 1e-12);
}

TEST(SensorMove, FlangeForSensorInvertsSensorPose) {
  const Eigen::Vector2d p_FS{0.04, -0.01};
  const Pose4 ee{0.3, -0.2, 0.05, 0.7};
  const Pose4 back = flange_for_sensor(sensor_pose(ee, p_FS), p_FS, ee.z_m);
  EXPECT_NEAR(back.x_m, ee.x_m, 1e-12);
  EXPECT_NEAR(back.y_m, ee.y_m, 1e-12);
  EXPECT_NEAR(back.r_rad, ee.r_rad, 1e-12);
}
