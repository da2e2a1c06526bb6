// The wake-up rule (BT.CPP requiresWakeUp/emitWakeUpSignal): Repeat, RetryUntilSuccessful,
// SequenceWithMemory, AsyncSequence and AsyncFallback return RUNNING between two iterations
// whose child was IDLE before the tick and completed within it, and ask for a wake-up; a child
// that had been RUNNING is followed within the same tick. Derived from BT.CPP 4.10
// repeat_node.cpp, retry_node.cpp, sequence_with_memory_node.cpp, sequence_node.cpp,
// fallback_node.cpp.
#include <gtest/gtest.h>

#include "bt_test_util.hpp"

namespace c2f::bt::testing {
namespace {

std::string S(const std::string& name, const std::string& statuses) {
  return "<Scripted name=\"" + name + "\" statuses=\"" + statuses + "\"/>";
}

TEST(WakeUp, RepeatOverASynchronousChildTakesOneTickPerCycle) {
  Harness h(tree_xml("<Repeat num_cycles=\"3\"><AlwaysSuccess/></Repeat>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_TRUE(h.tree().wake_up_requested());
  EXPECT_EQ(h.take(), (Lines{"T/Repeat: IDLE->RUNNING", "T/Repeat/AlwaysSuccess: IDLE->SUCCESS",
                             "T/Repeat/AlwaysSuccess: SUCCESS->IDLE"}));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_TRUE(h.tree().wake_up_requested());
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);  // the last cycle: no more to go, no wake-up
  EXPECT_FALSE(h.tree().wake_up_requested());
  EXPECT_NEAR(h.clock().now_s(), Harness::kTickPeriodS, 1e-12);  // only the last tick advanced it
}

TEST(WakeUp, RepeatFollowsAChildThatHadBeenRunningWithinTheTick) {
  Harness h(tree_xml("<Repeat num_cycles=\"3\">" + S("c", "SUCCESS;RUNNING;SUCCESS;SUCCESS") + "</Repeat>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);  // cycle 1, synchronous: wake-up
  EXPECT_TRUE(h.tree().wake_up_requested());
  h.take();
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);  // the child runs
  EXPECT_FALSE(h.tree().wake_up_requested());
  EXPECT_EQ(h.take(), (Lines{"T/Repeat/c: IDLE->RUNNING"}));
  // Cycle 2 ends a RUNNING child (no yield), cycle 3 follows in the same tick and is the last.
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(h.take(), (Lines{"T/Repeat/c: RUNNING->SUCCESS", "T/Repeat/c: SUCCESS->IDLE", "T/Repeat/c: IDLE->SUCCESS",
                             "T/Repeat/c: SUCCESS->IDLE", "T/Repeat: RUNNING->SUCCESS", "T/Repeat: SUCCESS->IDLE"}));
}

TEST(WakeUp, RetryYieldsBetweenSynchronousAttempts) {
  Harness h(tree_xml("<RetryUntilSuccessful num_attempts=\"3\">" + S("c", "FAILURE;FAILURE;SUCCESS") +
                     "</RetryUntilSuccessful>"));
  const RunResult r = h.run();
  EXPECT_EQ(r.status, NodeStatus::kSuccess);
  EXPECT_EQ(r.ticks, 3);
  EXPECT_NEAR(h.clock().now_s(), Harness::kTickPeriodS, 1e-12);
}

TEST(WakeUp, RetryOfARunningChildRetriesWithinTheTick) {
  Harness h(tree_xml("<RetryUntilSuccessful num_attempts=\"3\">" + S("c", "RUNNING;FAILURE;SUCCESS") +
                     "</RetryUntilSuccessful>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);  // FAILURE of a RUNNING child: the retry follows at once
}

TEST(WakeUp, LastAttemptDoesNotYield) {
  Harness h(tree_xml("<RetryUntilSuccessful num_attempts=\"2\"><AlwaysFailure/></RetryUntilSuccessful>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
  EXPECT_FALSE(h.tree().wake_up_requested());
}

TEST(WakeUp, SequenceWithMemoryYieldsAfterEachSynchronousChild) {
  Harness h(tree_xml("<SequenceWithMemory>" + S("a", "SUCCESS") + S("b", "SUCCESS") + S("c", "SUCCESS") +
                     "</SequenceWithMemory>"));
  const RunResult r = h.run();
  EXPECT_EQ(r.status, NodeStatus::kSuccess);
  EXPECT_EQ(r.ticks, 3);
}

TEST(WakeUp, PlainSequenceAndFallbackDoNotYield) {
  Harness s(tree_xml("<Sequence>" + S("a", "SUCCESS") + S("b", "SUCCESS") + "</Sequence>"));
  EXPECT_EQ(s.tick(), NodeStatus::kSuccess);
  Harness f(tree_xml("<Fallback>" + S("a", "FAILURE") + S("b", "SUCCESS") + "</Fallback>"));
  EXPECT_EQ(f.tick(), NodeStatus::kSuccess);
  EXPECT_FALSE(f.tree().wake_up_requested());
}

TEST(WakeUp, AsyncSequenceYieldsBetweenSynchronousChildren) {
  Harness h(
      tree_xml("<AsyncSequence>" + S("a", "SUCCESS") + S("b", "SUCCESS") + S("c", "SUCCESS") + "</AsyncSequence>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.take(), (Lines{"T/AsyncSequence: IDLE->RUNNING", "T/AsyncSequence/a: IDLE->SUCCESS"}));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.take(), (Lines{"T/AsyncSequence/b: IDLE->SUCCESS"}));
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(h.take(), (Lines{"T/AsyncSequence/c: IDLE->SUCCESS", "T/AsyncSequence/a: SUCCESS->IDLE",
                             "T/AsyncSequence/b: SUCCESS->IDLE", "T/AsyncSequence/c: SUCCESS->IDLE",
                             "T/AsyncSequence: RUNNING->SUCCESS", "T/AsyncSequence: SUCCESS->IDLE"}));
}

TEST(WakeUp, AsyncSequenceGoesOnAfterARunningChildWithinTheTick) {
  Harness h(tree_xml("<AsyncSequence>" + S("a", "RUNNING;SUCCESS") + S("b", "SUCCESS") + "</AsyncSequence>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_FALSE(h.tree().wake_up_requested());
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
}

TEST(WakeUp, AsyncSequenceFailureResetsAndFails) {
  Harness h(tree_xml("<AsyncSequence>" + S("a", "SUCCESS") + S("b", "FAILURE") + "</AsyncSequence>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
  EXPECT_EQ(h.take().back(), "T/AsyncSequence: FAILURE->IDLE");
}

TEST(WakeUp, AsyncFallbackYieldsBetweenSynchronousFailures) {
  Harness h(
      tree_xml("<AsyncFallback>" + S("a", "FAILURE") + S("b", "FAILURE") + S("c", "SUCCESS") + "</AsyncFallback>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  h.take();
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(h.take(), (Lines{"T/AsyncFallback/c: IDLE->SUCCESS", "T/AsyncFallback/a: FAILURE->IDLE",
                             "T/AsyncFallback/b: FAILURE->IDLE", "T/AsyncFallback/c: SUCCESS->IDLE",
                             "T/AsyncFallback: RUNNING->SUCCESS", "T/AsyncFallback: SUCCESS->IDLE"}));
}

TEST(WakeUp, AsyncFallbackAllFailing) {
  Harness h(tree_xml("<AsyncFallback><AlwaysFailure/><AlwaysFailure/></AsyncFallback>"));
  const RunResult r = h.run();
  EXPECT_EQ(r.status, NodeStatus::kFailure);
  EXPECT_EQ(r.ticks, 2);
}

TEST(WakeUp, SequenceStarIsSequenceWithMemory) {
  Harness h(tree_xml("<SequenceStar>" + S("a", "SUCCESS") + S("b", "FAILURE;SUCCESS") + "</SequenceStar>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);  // a synchronous: wake-up
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);  // b fails: the index stays at b
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);  // b retried, a not ticked again
  auto* a = dynamic_cast<ScriptedNode*>(h.tree().find_node("T/SequenceStar/a"));
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->tick_count(), 1u);
}

TEST(WakeUp, NodesWithoutATreeNeverYield) {
  // A node built by hand has no context: requires_wake_up() is false, so Repeat loops within
  // the tick (BT.CPP: a node without a wake-up instance).
  NodeConfig config;
  config.ports.emplace("num_cycles", PortBinding{"2", false, "", TypeInfo::of<int>(), std::any(2)});
  RepeatNode repeat("r", config);
  AlwaysSuccessNode leaf("leaf", NodeConfig{});
  repeat.set_child(&leaf);
  EXPECT_FALSE(repeat.requires_wake_up());
  EXPECT_EQ(repeat.execute_tick(), NodeStatus::kSuccess);
}

TEST(HaltTree, ResetsLeavesLeftCompletedBelowAFinishedBranch) {
  // IfThenElse with two children returns FAILURE without resetting its condition (BT.CPP); a
  // Sequence above it then stays RUNNING on its next child; haltTree resets the condition.
  Harness h(tree_xml("<Sequence><ForceSuccess><IfThenElse>" + S("cond", "FAILURE") + S("then", "SUCCESS") +
                     "</IfThenElse></ForceSuccess>" + S("wait", "RUNNING") + "</Sequence>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  h.take();
  h.tree().halt();
  // The root's halt resets its children (ForceSuccess was left SUCCESS) and halts `wait`; the
  // second pass reaches the IfThenElse and resets its condition.
  EXPECT_EQ(h.take(), (Lines{"T/Sequence/ForceSuccess: SUCCESS->IDLE", "T/Sequence/wait: RUNNING->IDLE",
                             "T/Sequence: RUNNING->IDLE", "T/Sequence/ForceSuccess/IfThenElse/cond: FAILURE->IDLE"}));
}

TEST(HaltTree, RunsOnHaltedOfEveryNode) {
  Harness h(
      tree_xml("<Sequence _onHalted=\"n := n + 1\"><Script code=\"n := 0\"/>"
               "<AlwaysSuccess _onHalted=\"n := n + 10\"/>" +
               S("run", "RUNNING") + "</Sequence>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  h.tree().halt();
  // Sequence halted by the tree, then once more by the visit; the leaf once, by the visit.
  EXPECT_EQ(h.blackboard().get<std::int64_t>("n"), 12);
}

}  // namespace
}  // namespace c2f::bt::testing
