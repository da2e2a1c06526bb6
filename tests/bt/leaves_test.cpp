// Leaves (Scripted, Sleep, SetBlackboard, Script, ScriptCondition) and the pre/post-condition
// attributes (BT.CPP 4.x TreeNode::checkPreConditions / checkPostConditions).
#include <gtest/gtest.h>

#include "bt_test_util.hpp"

namespace c2f::bt::testing {
namespace {

TEST(Scripted, ReturnsListedStatusesThenRepeatsTheLast) {
  Harness h(tree_xml("<Scripted statuses=\"RUNNING;SUCCESS;FAILURE\"/>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
}

TEST(Scripted, HaltDoesNotRewind) {
  Harness h(tree_xml("<Scripted statuses=\"RUNNING;RUNNING;SUCCESS\"/>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  h.tree().halt();
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
}

TEST(Scripted, BadStatusIsALoadError) {
  EXPECT_THROW(Harness(tree_xml("<Scripted statuses=\"RUNNING;DONE\"/>")), LoadError);
  EXPECT_THROW(Harness(tree_xml("<Scripted statuses=\"IDLE\"/>")), LoadError);
}

TEST(Sleep, RunsForMsecOnTheTreeClock) {
  Harness h(tree_xml("<Sleep msec=\"50\"/>"));
  const RunResult r = h.run();
  EXPECT_EQ(r.status, NodeStatus::kSuccess);
  EXPECT_EQ(r.ticks, 4);  // t = 0, 20, 40 running; 60 >= 50
}

TEST(Sleep, ZeroIsImmediate) {
  Harness h(tree_xml("<Sleep msec=\"0\"/>"));
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
}

TEST(Sleep, HaltedAndRestartedWaitsAgain) {
  Harness h(tree_xml("<Sleep msec=\"30\"/>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  h.tree().halt();
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);  // restarted at t = 20 ms
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);  // 20 ms elapsed
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
}

TEST(SetBlackboard, WritesTextConvertedOnTypedRead) {
  Harness h(tree_xml("<SetBlackboard value=\"42\" output_key=\"answer\"/>"));
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(h.blackboard().get<std::string>("answer"), "42");
  EXPECT_EQ(h.blackboard().get<int>("answer"), 42);
}

TEST(SetBlackboard, CopiesAnEntryWithItsType) {
  Harness h(
      tree_xml("<Sequence><Script code=\"src := 2.5\"/><SetBlackboard value=\"{src}\" output_key=\"dst\"/>"
               "</Sequence>"));
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(h.blackboard().get<double>("dst"), 2.5);
  EXPECT_THROW(h.blackboard().set<std::string>("dst", "not a number"), BlackboardError);
}

TEST(SetBlackboard, EmptySourceFails) {
  Harness h(tree_xml("<SetBlackboard value=\"{nothing}\" output_key=\"dst\"/>"));
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
}

TEST(Script, AssignsAndScriptConditionReads) {
  Harness h(tree_xml("<Sequence><Script code=\"x := 3; y := x * 2\"/><ScriptCondition code=\"y == 6\"/></Sequence>"));
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(h.blackboard().get<int>("y"), 6);
}

TEST(ScriptCondition, FalseIsFailure) {
  Harness h(tree_xml("<ScriptCondition code=\"1 > 2\"/>"));
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
}

TEST(Script, RuntimeErrorPropagatesAsException) {
  Harness h(tree_xml("<ScriptCondition code=\"undefined_var == 1\"/>"));
  EXPECT_THROW(h.tick(), std::exception);
}

TEST(PreConditions, SuccessIfAndFailureIfSubstituteTheTick) {
  Harness h(
      tree_xml("<Sequence><Script code=\"a := 1\"/><AlwaysFailure _successIf=\"a == 1\"/>"
               "<AlwaysSuccess name=\"x\" _failureIf=\"a == 1\"/></Sequence>"));
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
  const Lines l = h.take();
  EXPECT_NE(std::find(l.begin(), l.end(), "T/Sequence/AlwaysFailure: IDLE->SUCCESS"), l.end());
  EXPECT_NE(std::find(l.begin(), l.end(), "T/Sequence/x: IDLE->FAILURE"), l.end());
}

TEST(PreConditions, FailureIfIsCheckedBeforeSuccessIf) {
  Harness h(tree_xml("<AlwaysSuccess _successIf=\"true\" _failureIf=\"true\"/>"));
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
}

TEST(PreConditions, WhileFalseHaltsARunningNode) {
  Harness h(tree_xml("<Scripted name=\"a\" statuses=\"RUNNING\" _while=\"go\"/>"));
  h.blackboard().set<bool>("go", true);
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  h.blackboard().set<bool>("go", false);
  h.take();
  EXPECT_EQ(h.tick(), NodeStatus::kSkipped);
  EXPECT_EQ(h.take(), (Lines{"T/a: RUNNING->IDLE"}));
}

TEST(PreConditions, WhileFalseOnIdleSkips) {
  Harness h(tree_xml("<Sequence><AlwaysFailure _while=\"false\"/><AlwaysSuccess/></Sequence>"));
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
}

TEST(PreConditions, SkipIfOnlyAppliesWhenIdle) {
  // _skipIf is not re-evaluated while the node is RUNNING (BT.CPP checkPreConditions).
  Harness h(tree_xml("<Scripted statuses=\"RUNNING;SUCCESS\" _skipIf=\"skip\"/>"));
  h.blackboard().set<bool>("skip", false);
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  h.blackboard().set<bool>("skip", true);
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(h.tick(), NodeStatus::kSkipped);
}

TEST(PostConditions, OnSuccessOnFailurePostAndOnHalted) {
  Harness h(
      tree_xml("<Sequence><Script code=\"n := 0; r := ''\"/>"
               "<AlwaysSuccess _onSuccess=\"r := 'ok'\" _post=\"n += 1\"/>"
               "<AlwaysFailure _onFailure=\"r := r .. '+failed'\" _post=\"n += 1\"/></Sequence>"));
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
  EXPECT_EQ(h.blackboard().get<std::string>("r"), "ok+failed");
  EXPECT_EQ(h.blackboard().get<int>("n"), 2);

  Harness g(tree_xml("<Scripted statuses=\"RUNNING\" _onHalted=\"halted := true\"/>"));
  EXPECT_EQ(g.tick(), NodeStatus::kRunning);
  g.tree().halt();
  EXPECT_EQ(g.blackboard().get<bool>("halted"), true);
}

TEST(PreConditions, RootScopeFromScript) {
  Harness h(tree_xml("<Script code=\"@k := 7\"/>"));
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(h.blackboard().get<int>("k"), 7);
}

}  // namespace
}  // namespace c2f::bt::testing
