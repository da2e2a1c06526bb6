// Each injected fault must surface as fault() with a clear reason within the bound (200 ms),
// and the controller must have received a stop (ResetRobot) afterwards.
#include <gtest/gtest.h>

#include <functional>

#include "fake_mg400.hpp"
#include "mg400_test_util.hpp"
#include "robot/mg400/mg400_robot.hpp"

namespace c2f::robot::mg400::testing {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

struct FaultCase {
  const char* name;
  /// Injected before the move starts (error replies) or while the arm moves.
  bool before_move;
  std::function<void(FakeMg400&)> inject;
  const char* expected_reason;
};

class Mg400FaultTest : public ::testing::TestWithParam<FaultCase> {};

TEST_P(Mg400FaultTest, FaultIsReportedQuicklyAndTheArmIsStopped) {
  const FaultCase& c = GetParam();
  FakeMg400 fake;
  Mg400Robot robot(fake_config(fake));
  const geometry::Pose4 far{0.300, 0.0, 0.250, 0.0};  // 100 mm at 10 mm/s: still moving during the test

  Clock::time_point t0;
  if (c.before_move) {
    c.inject(fake);
    t0 = Clock::now();
    EXPECT_FALSE(robot.move_linear(far, 0.01));
  } else {
    ASSERT_TRUE(robot.move_linear(far, 0.01));
    std::this_thread::sleep_for(30ms);
    ASSERT_TRUE(robot.is_moving());
    t0 = Clock::now();
    c.inject(fake);
  }
  std::string reason;
  while ((reason = robot.fault()).empty() && Clock::now() - t0 < 3s) std::this_thread::sleep_for(1ms);
  const auto latency = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - t0);
  ASSERT_FALSE(reason.empty()) << "no fault reported";
  // The no-reply case can only be detected once the reply timeout has passed.
  const auto allowed = kFaultBound + (std::string(c.name) == "no_reply" ? fake_config(fake).timeouts.reply : 0ms);
  EXPECT_LE(latency, allowed) << reason;
  EXPECT_NE(reason.find(c.expected_reason), std::string::npos) << reason;
  std::printf("[ fault    ] %-18s %4lld ms  %s\n", c.name, static_cast<long long>(latency.count()), reason.c_str());

  EXPECT_TRUE(fake.wait_for_command("ResetRobot", t0, 1000ms)) << "the controller received no stop";
  // The stop's reply may still be on its way when the fake has logged the command.
  const auto stop_deadline = Clock::now() + 1s;
  while (!robot.fault_stop_sent() && Clock::now() < stop_deadline) std::this_thread::sleep_for(1ms);
  EXPECT_TRUE(robot.fault_stop_sent());
  EXPECT_FALSE(robot.is_moving());
  // A faulted robot refuses further motion, naming the fault.
  const CommandResult again = robot.move_linear({0.31, 0.0, 0.15, 0.0}, 0.01);
  EXPECT_FALSE(again);
  EXPECT_NE(again.reason.find(reason.substr(0, 20)), std::string::npos) << again.reason;
}

INSTANTIATE_TEST_SUITE_P(
    Injected, Mg400FaultTest,
    ::testing::Values(
        FaultCase{"drop_feedback", false, [](FakeMg400& f) { f.drop_connection(Port::kFeedback); },
                  "closed by the controller"},
        FaultCase{"drop_motion", false, [](FakeMg400& f) { f.drop_connection(Port::kMotion); }, "motion connection"},
        FaultCase{"drop_dashboard", false, [](FakeMg400& f) { f.drop_connection(Port::kDashboard); },
                  "dashboard connection"},
        FaultCase{"alarm", false, [](FakeMg400& f) { f.raise_alarm(); }, "robot in alarm: ROBOT_MODE_ERROR (9)"},
        FaultCase{"stalled_feedback", false, [](FakeMg400& f) { f.stall_feedback(); }, "feedback silent for"},
        FaultCase{"short_packet", false, [](FakeMg400& f) { f.send_short_packet(700); },
                  "short packet: 700 of 1440 bytes"},
        FaultCase{"wrong_test_value", false, [](FakeMg400& f) { f.send_wrong_test_value(); },
                  "TestValue (byte 48) is 0xDEADBEEFDEADBEEF"},
        FaultCase{"error_reply", true, [](FakeMg400& f) { f.fail_next("MovL", -40001); },
                  "refused by the controller: parameter 1 is out of range (-40001)"},
        FaultCase{"malformed_reply", true, [](FakeMg400& f) { f.malform_next("MovL", "0,{,MovL(;"); },
                  "malformed reply '0,{,MovL(;'"},
        FaultCase{"no_reply", true, [](FakeMg400& f) { f.ignore_next("MovL"); }, "no reply within 150 ms"}),
    [](const ::testing::TestParamInfo<FaultCase>& info) { return std::string(info.param.name); });

TEST(Mg400Fault, MoveThatNeverArrivesTimesOut) {
  FakeMg400 fake;
  Mg400Config config = fake_config(fake);
  config.move_timeout_margin = 100ms;
  Mg400Robot robot(config);
  // 20 mm at 100 mm/s: due after 1.5 x 0.2 s + 0.1 s. The fake's servo freezes on the way.
  const auto t0 = Clock::now();
  ASSERT_TRUE(robot.move_linear({0.300, 0.0, 0.170, 0.0}, 0.1));
  std::this_thread::sleep_for(30ms);
  fake.freeze_motion();
  std::string reason;
  while ((reason = robot.fault()).empty() && Clock::now() - t0 < 5s) std::this_thread::sleep_for(1ms);
  const auto latency = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - t0);
  EXPECT_NE(reason.find("did not arrive in time"), std::string::npos) << reason;
  EXPECT_GE(latency, 390ms);
  EXPECT_TRUE(fake.wait_for_command("ResetRobot", t0, 1000ms));
}

}  // namespace
}  // namespace c2f::robot::mg400::testing
