// The pure planning functions of the MG400 backend: speed steps and SpeedFactor, feedback
// periods, the wrist's short way inside the cable range, state refusals, J1's range.
#include <gtest/gtest.h>

#include "robot/mg400/robot_state.hpp"
#include "robot/mg400/safety.hpp"
#include "robot/mg400/speed.hpp"
#include "robot/mg400/wrist.hpp"

namespace c2f::robot::mg400 {
namespace {

TEST(Mg400Speed, RatioIsTheNearestStepAndSpeedFactorSlowsTheArm) {
  const LinearSpeedPlan p = plan_linear_speed(0.1, 1.0, 100);
  EXPECT_EQ(p.speed_ratio_percent, 10);
  EXPECT_NEAR(p.effective_m_s, 0.1, 1e-12);
  EXPECT_EQ(p.refusal, "");
  const LinearSpeedPlan slowed = plan_linear_speed(0.1, 1.0, 30);
  EXPECT_EQ(slowed.speed_ratio_percent, 10);
  EXPECT_NEAR(slowed.effective_m_s, 0.03, 1e-12);
  EXPECT_EQ(plan_linear_speed(0.044, 1.0, 100).speed_ratio_percent, 4);
}

TEST(Mg400Speed, UnrepresentableSpeedsAreRefusedSayingSo) {
  const LinearSpeedPlan tiny = plan_linear_speed(0.004, 1.0, 100);
  EXPECT_EQ(tiny.refusal,
            "speed = 4.0 mm/s cannot be represented: the controller's linear speed comes in 1 % steps of 10.0 mm/s "
            "(SpeedL=1..100 of --full-speed-mm-s 1000), and the nearest, 10.0 mm/s, is more than 20 % off");
  EXPECT_NE(plan_linear_speed(0.014, 1.0, 100).refusal, "");  // 1 % = 10 mm/s is 29 % off
  EXPECT_EQ(plan_linear_speed(0.025, 1.0, 100).refusal, "");  // 3 % = 30 mm/s is 20 % off
  EXPECT_NE(plan_linear_speed(1.2, 1.0, 100).refusal.find("above the controller's full scale"), std::string::npos);
  EXPECT_EQ(plan_linear_speed(0.005, 0.25, 100).refusal, "");  // 2 % of a 250 mm/s scale
}

TEST(Mg400Speed, SpeedFactorFromScalingAndFeedbackPeriods) {
  EXPECT_EQ(speed_factor_from_scaling(0.3), 30);
  EXPECT_EQ(speed_factor_from_scaling(1.0), 100);
  EXPECT_EQ(speed_factor_from_scaling(30.0), 30);
  EXPECT_EQ(speed_factor_from_scaling(0.0), 0);
  EXPECT_EQ(speed_factor_from_scaling(150.0), 0);
  EXPECT_EQ(feedback_period_ms_for_port(30004), 8);
  EXPECT_EQ(feedback_period_ms_for_port(30005), 200);
  EXPECT_EQ(feedback_period_ms_for_port(30006), 50);
  EXPECT_EQ(feedback_silence_limit_ms(8), 100);
  EXPECT_EQ(feedback_silence_limit_ms(200), 600);
}

TEST(Mg400Wrist, ShortWayInsideTheRangeOtherwiseTheLongWayNeverOutside) {
  EXPECT_DOUBLE_EQ(*choose_wire_r(0, 10, -180, 180), 10);
  EXPECT_DOUBLE_EQ(*choose_wire_r(170, -170, -90, 270), 190);    // 20 deg the short way
  EXPECT_DOUBLE_EQ(*choose_wire_r(170, -170, -180, 180), -170);  // the short way leaves the range
  EXPECT_DOUBLE_EQ(*choose_wire_r(200, 170, -340, 340), 170);
  EXPECT_DOUBLE_EQ(*choose_wire_r(-100, 250, -300, 300), -110);
  EXPECT_FALSE(choose_wire_r(0, 90, -10, 10));
}

TEST(Mg400State, RefusalsNameTheMode) {
  EXPECT_EQ(state_refusal(10, true), "the arm is paused (mode 10): resume it in DobotStudio or send Continue");
  for (long long mode : {1, 2, 3, 4, 6, 8, 9, 11, 42}) {
    const std::string why = state_refusal(mode, true);
    EXPECT_NE(why.find(std::to_string(mode)), std::string::npos) << mode << ": " << why;
  }
  EXPECT_EQ(state_refusal(5, true), "");
  EXPECT_EQ(state_refusal(7, true), "");
  EXPECT_EQ(state_refusal(5, false), "the arm is not enabled (EnableStatus 0 in ROBOT_MODE_ENABLE (5))");
}

TEST(Mg400Safety, J1RangeOfPointsAndOfTheStraightPath) {
  SafetyLimits limits;
  EXPECT_EQ(limits.check_pose({0.0, 0.30, 0.15, 0}), "");  // J1 = 90 deg
  EXPECT_NE(limits.check_pose({-0.30, 0.03, 0.15, 0}).find("outside the base joint's range"), std::string::npos);
  // 155 deg to -155 deg: both ends inside, but the straight path passes behind the base.
  const geometry::Pose4 a{-0.272, 0.127, 0.15, 0}, b{-0.272, -0.127, 0.15, 0};
  EXPECT_EQ(limits.check_pose(a), "");
  EXPECT_NE(limits.check_segment(a, b).find("passes behind the base"), std::string::npos);
  EXPECT_EQ(limits.check_segment(a, {0.0, 0.30, 0.15, 0}), "");
}

}  // namespace
}  // namespace c2f::robot::mg400
