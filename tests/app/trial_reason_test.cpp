#include "app/trial_reason.hpp"

#include <gtest/gtest.h>

namespace c2f::app {
namespace {

ExecutionResult ended(bt::NodeStatus status, bool tick_limit = false) {
  ExecutionResult r;
  r.status = status;
  r.ticks = 42;
  r.hit_tick_limit = tick_limit;
  return r;
}

TEST(TrialReason, AFaultNamesTheSkillItStopped) {
  const std::string fault = "object 'octagon' left the table at (261.0, 260.0, -0.0) mm";
  EXPECT_EQ(trial_reason("", fault, ended(bt::NodeStatus::kFailure), "PushStage2: robot fault: " + fault),
            "PushStage2: robot fault: " + fault);
  // No skill saw it (it came between skills): the fault alone.
  EXPECT_EQ(trial_reason("", fault, ended(bt::NodeStatus::kFailure), "PushStage1: earlier, unrelated"),
            "fault: " + fault);
}

TEST(TrialReason, ErrorThenSkillThenTickLimit) {
  EXPECT_EQ(trial_reason("tree.xml: error while ticking: boom", "x", ended(bt::NodeStatus::kFailure), "S: y"),
            "tree.xml: error while ticking: boom");
  EXPECT_EQ(trial_reason("", "", ended(bt::NodeStatus::kFailure), "PushStage1: contact lost for good"),
            "PushStage1: contact lost for good");
  EXPECT_EQ(trial_reason("", "", ended(bt::NodeStatus::kRunning, true), ""), "still RUNNING after 42 ticks");
  EXPECT_EQ(trial_reason("", "", ended(bt::NodeStatus::kFailure), ""), "the tree returned FAILURE");
  EXPECT_EQ(trial_reason("", "", ended(bt::NodeStatus::kSuccess), "S: stale"), "");
}

}  // namespace
}  // namespace c2f::app

namespace c2f::app {
namespace {

TEST(TrialStatus, AnErrorOrARobotFaultIsAFault) {
  EXPECT_EQ(trial_status(ended(bt::NodeStatus::kSuccess), "", ""), db::TrialStatus::kSuccess);
  EXPECT_EQ(trial_status(ended(bt::NodeStatus::kFailure), "", ""), db::TrialStatus::kFailure);
  EXPECT_EQ(trial_status(ended(bt::NodeStatus::kRunning, true), "", ""), db::TrialStatus::kFailure);
  EXPECT_EQ(trial_status(ended(bt::NodeStatus::kFailure), "t.xml: error while ticking: x", ""),
            db::TrialStatus::kFault);
  EXPECT_EQ(trial_status(ended(bt::NodeStatus::kSuccess), "", "left the table"), db::TrialStatus::kFault);
}

}  // namespace
}  // namespace c2f::app
