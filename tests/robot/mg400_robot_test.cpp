#include <gtest/gtest.h>

#include <algorithm>

#include "fake_mg400.hpp"
#include "mg400_test_util.hpp"
#include "robot/mg400/mg400_robot.hpp"

namespace c2f::robot::mg400::testing {
namespace {

using namespace std::chrono_literals;

std::ptrdiff_t index_of(const std::vector<LoggedCommand>& log, const std::string& name) {
  const auto it =
      std::find_if(log.begin(), log.end(), [&](const LoggedCommand& c) { return command_name(c.text) == name; });
  return it == log.end() ? -1 : it - log.begin();
}

TEST(Mg400Robot, StartsUpEnablesAndReadsThePose) {
  FakeMg400 fake;
  Mg400Robot robot(fake_config(fake));
  EXPECT_EQ(fake.commands(Port::kDashboard),
            (std::vector<std::string>{"RobotMode()", "EnableRobot()", "SpeedFactor(100)", "User(0)", "Tool(0)",
                                      "AccL(50)", "GetPose()"}));
  EXPECT_EQ(fake.commands(Port::kMotion), std::vector<std::string>{"Sync()"});
  const geometry::Pose4 p = robot.end_effector_pose();
  EXPECT_NEAR(p.x_m, 0.300, 1e-9);
  EXPECT_NEAR(p.z_m, 0.150, 1e-9);
  EXPECT_FALSE(robot.is_moving());
  EXPECT_EQ(robot.fault(), "");
}

TEST(Mg400Robot, CommandStreamIsOneMovLPerMoveAndArrivalComesFromFeedback) {
  FakeMg400 fake;
  {
    Mg400Robot robot(fake_config(fake));
    const geometry::Pose4 a{0.320, 0.010, 0.140, 0.1};
    const geometry::Pose4 b{0.320, -0.010, 0.140, 0.0};
    ASSERT_TRUE(robot.move_linear(a, 0.1));
    // Not arrived until the feedback says so: the fake needs ~25 ms for this move at 100 mm/s.
    EXPECT_TRUE(robot.is_moving());
    ASSERT_TRUE(robot.wait_until_arrived(3000ms)) << robot.fault();
    const auto at_a = fake.pose();
    EXPECT_NEAR(at_a[0], 320, 0.5);
    EXPECT_NEAR(at_a[1], 10, 0.5);
    EXPECT_NEAR(at_a[3], 5.7296, 0.01);
    EXPECT_NEAR(robot.end_effector_pose().y_m, 0.010, 0.5e-3);

    ASSERT_TRUE(robot.move_linear(b, 0.04));
    EXPECT_TRUE(robot.is_moving());
    ASSERT_TRUE(robot.wait_until_arrived(3000ms)) << robot.fault();
    EXPECT_FALSE(robot.is_moving());
    EXPECT_NEAR(fake.pose()[1], -10, 0.5);
    EXPECT_EQ(robot.fault(), "");
  }
  EXPECT_EQ(fake.commands(Port::kMotion),
            (std::vector<std::string>{"Sync()", "MovL(320,10,140,5.7296,SpeedL=10)", "MovL(320,-10,140,0,SpeedL=4)"}));
  const std::vector<LoggedCommand> log = fake.log();
  const auto enable = index_of(log, "EnableRobot");
  const auto first_move = index_of(log, "MovL");
  ASSERT_GE(enable, 0);
  EXPECT_LT(enable, first_move);
  EXPECT_EQ(fake.commands(Port::kDashboard).back(), "DisableRobot()");
}

TEST(Mg400Robot, TableHeightOffsetIsAppliedOnTheWire) {
  FakeMg400 fake;
  Mg400Config config = fake_config(fake);
  config.table_z_in_base_m = 0.100;  // the fake's z = 150 mm in the base is 50 mm above the table
  config.limits.z_min_m = 0.02;
  Mg400Robot robot(config);
  EXPECT_NEAR(robot.end_effector_pose().z_m, 0.050, 1e-9);
  ASSERT_TRUE(robot.move_linear({0.300, 0.0, 0.040, 0.0}, 0.1));
  ASSERT_TRUE(robot.wait_until_arrived(3000ms));
  EXPECT_EQ(fake.commands(Port::kMotion), (std::vector<std::string>{"Sync()", "MovL(300,0,140,0,SpeedL=10)"}));
}

TEST(Mg400Robot, UnsafeMovesAreRefusedBeforeSending) {
  FakeMg400 fake;
  Mg400Robot robot(fake_config(fake));
  const CommandResult outside = robot.move_linear({0.512, 0.0, 0.15, 0.0}, 0.05);
  EXPECT_FALSE(outside);
  EXPECT_EQ(outside.reason, "x = 512.0 mm is outside the workspace (x <= 440.0 mm)");
  const CommandResult fast = robot.move_linear({0.31, 0.0, 0.15, 0.0}, 0.5);
  EXPECT_FALSE(fast);
  EXPECT_NE(fast.reason.find("exceeds the limit"), std::string::npos);
  EXPECT_FALSE(robot.move_velocity({0.01, 0, 0, 0}));
  const CommandResult behind = robot.move_linear({-0.30, 0.03, 0.15, 0.0}, 0.05);  // J1 = 174 deg
  EXPECT_FALSE(behind);
  EXPECT_NE(behind.reason.find("J1 = 174.3 deg"), std::string::npos) << behind.reason;
  const CommandResult slow = robot.move_linear({0.31, 0.0, 0.15, 0.0}, 0.004);  // below SpeedL=1 (10 mm/s)
  EXPECT_FALSE(slow);
  EXPECT_NE(slow.reason.find("cannot be represented"), std::string::npos) << slow.reason;
  EXPECT_EQ(fake.commands(Port::kMotion), std::vector<std::string>{"Sync()"});
  EXPECT_EQ(robot.fault(), "");
}

TEST(Mg400Robot, StopSendsResetRobotAndEndsTheMove) {
  FakeMg400 fake;
  Mg400Robot robot(fake_config(fake));
  ASSERT_TRUE(robot.move_linear({0.300, 0.0, 0.250, 0.0}, 0.01));  // 10 s at 10 mm/s
  std::this_thread::sleep_for(50ms);
  robot.stop();
  EXPECT_FALSE(robot.is_moving());
  const auto dashboard = fake.commands(Port::kDashboard);
  EXPECT_EQ(dashboard.back(), "ResetRobot()");
  const double z = fake.pose()[2];
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(fake.pose()[2], z);  // the fake's queue was cleared: it stays where it stopped
  EXPECT_LT(z, 160.0);
  EXPECT_EQ(robot.fault(), "");
}

TEST(Mg400Robot, RefusesToStartInAlarmAndCannotConnectIsClear) {
  {
    FakeMg400 fake;
    fake.raise_alarm();
    try {
      Mg400Robot robot(fake_config(fake));
      FAIL();
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("ROBOT_MODE_ERROR (9)"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fake.commands(Port::kMotion).empty());
  }
  Mg400Config nobody;
  nobody.endpoint = {"127.0.0.1", 1, 2, 3};
  nobody.timeouts.connect = 200ms;
  try {
    Mg400Robot robot(nobody);
    FAIL();
  } catch (const ConnectionError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot connect to 127.0.0.1:1"), std::string::npos) << e.what();
  }
}

TEST(Mg400Client, SyncWaitsForTheQueue) {
  FakeMg400 fake;
  Mg400Client client({"127.0.0.1", fake.dashboard_port(), fake.motion_port(), fake.feedback_port()}, {});
  client.enable_robot();
  EXPECT_EQ(client.robot_mode(), 5);
  client.motion(format_movl(310, 0, 150, 0, 5));  // 10 mm at 50 mm/s
  client.sync(2000ms);
  EXPECT_NEAR(fake.pose()[0], 310, 1e-6);
  const auto pose = client.get_pose();
  EXPECT_NEAR(pose[0], 310, 1e-6);
  EXPECT_THROW(client.dashboard("SpeedFactor(500)"), CommandError);
  try {
    client.dashboard("Frobnicate()");
  } catch (const CommandError& e) {
    EXPECT_EQ(std::string(e.what()), "Frobnicate() refused by the controller: unknown command (-10000)");
    EXPECT_EQ(e.error_id(), -10000);
  }
}

}  // namespace
}  // namespace c2f::robot::mg400::testing
