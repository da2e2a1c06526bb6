#include "control/tactile_servo.hpp"

#include <gtest/gtest.h>

using namespace c2f::control;

TEST(TactileServo, PressesInWhenShallowAndBacksOffWhenDeep) {
  TactileServo servo({.reference_depth_m = 0.002, .depth = {.kp = 0.5}, .angle = {.kp = 0.5}});
  EXPECT_NEAR(servo.update(0.001, 0.0, 1.0).normal_m, 0.0005, 1e-12);
  servo.reset();
  EXPECT_NEAR(servo.update(0.004, 0.0, 1.0).normal_m, -0.001, 1e-12);
}

TEST(TactileServo, TurnsTowardTheSurfaceNormal) {
  TactileServo servo({.reference_depth_m = 0.002, .depth = {.kp = 0.5}, .angle = {.kp = 0.5}});
  const ServoCorrection left = servo.update(0.002, 0.2, 1.0);
  EXPECT_NEAR(left.yaw_rad, 0.1, 1e-12);
  EXPECT_NEAR(left.normal_m, 0.0, 1e-12);
  servo.reset();
  EXPECT_LT(servo.update(0.002, -0.3, 1.0).yaw_rad, 0.0);
}

TEST(TactileServo, ConvergesOnASimulatedFace) {
  // A plane fixed in the world; depth and angle follow exactly from the sensor's pose.
  TactileServo servo;
  double depth = 0.0005, angle = 0.4;
  for (int i = 0; i < 50; ++i) {
    const ServoCorrection c = servo.update(depth, angle, 1.0);
    depth += c.normal_m;
    angle -= c.yaw_rad;
  }
  EXPECT_NEAR(depth, servo.params().reference_depth_m, 1e-6);
  EXPECT_NEAR(angle, 0.0, 1e-6);
}
