// Controls: SUCCESS / FAILURE / RUNNING / SKIPPED paths, halting, re-ticking, transition order.
// Expected traces follow BehaviorTree.CPP 4.x src/controls/*.cpp (see the comments).
#include <gtest/gtest.h>

#include "bt_test_util.hpp"

namespace c2f::bt::testing {
namespace {

std::string S(const std::string& name, const std::string& statuses) {
  return "<Scripted name=\"" + name + "\" statuses=\"" + statuses + "\"/>";
}

TEST(Sequence, SuccessAfterRunningResetsChildrenBeforeReportingSuccess) {
  Harness h(tree_xml("<Sequence>" + S("a", "SUCCESS") + S("b", "RUNNING;SUCCESS") + "</Sequence>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.take(),
            (Lines{"T/Sequence: IDLE->RUNNING", "T/Sequence/a: IDLE->SUCCESS", "T/Sequence/b: IDLE->RUNNING"}));
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(h.take(),
            (Lines{"T/Sequence/b: RUNNING->SUCCESS", "T/Sequence/a: SUCCESS->IDLE", "T/Sequence/b: SUCCESS->IDLE",
                   "T/Sequence: RUNNING->SUCCESS", "T/Sequence: SUCCESS->IDLE"}));
}

TEST(Sequence, FailureResetsAllChildrenAndRestartsFromFirst) {
  Harness h(tree_xml("<Sequence>" + S("a", "SUCCESS") + S("b", "FAILURE;SUCCESS") + S("c", "SUCCESS") + "</Sequence>"));
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
  EXPECT_EQ(h.take(), (Lines{"T/Sequence: IDLE->RUNNING", "T/Sequence/a: IDLE->SUCCESS", "T/Sequence/b: IDLE->FAILURE",
                             "T/Sequence/a: SUCCESS->IDLE", "T/Sequence/b: FAILURE->IDLE",
                             "T/Sequence: RUNNING->FAILURE", "T/Sequence: FAILURE->IDLE"}));
  // Re-ticking after completion starts again at `a`.
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  const Lines second = h.take();
  ASSERT_GE(second.size(), 2u);
  EXPECT_EQ(second[1], "T/Sequence/a: IDLE->SUCCESS");
}

TEST(Sequence, AllChildrenSkippedReturnsSkippedAndStaysRunning) {
  // BT.CPP: setStatus(RUNNING) first; SKIPPED is returned but never stored (executeTick), so
  // the Sequence keeps RUNNING and tickRoot does not reset it (not completed).
  Harness h(tree_xml("<Sequence><AlwaysSuccess _skipIf=\"true\"/><AlwaysFailure _skipIf=\"1\"/></Sequence>"));
  EXPECT_EQ(h.tick(), NodeStatus::kSkipped);
  EXPECT_EQ(h.take(), (Lines{"T/Sequence: IDLE->RUNNING"}));
}

TEST(Sequence, SkippedChildIsPassedOver) {
  Harness h(tree_xml("<Sequence><AlwaysFailure _skipIf=\"true\"/>" + S("b", "SUCCESS") + "</Sequence>"));
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(h.take(), (Lines{"T/Sequence: IDLE->RUNNING", "T/Sequence/b: IDLE->SUCCESS", "T/Sequence/b: SUCCESS->IDLE",
                             "T/Sequence: RUNNING->SUCCESS", "T/Sequence: SUCCESS->IDLE"}));
}

TEST(Sequence, HaltHaltsTheRunningChild) {
  Harness h(tree_xml("<Sequence>" + S("a", "SUCCESS") + S("b", "RUNNING") + "</Sequence>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  h.take();
  h.tree().halt();
  EXPECT_EQ(h.take(),
            (Lines{"T/Sequence/a: SUCCESS->IDLE", "T/Sequence/b: RUNNING->IDLE", "T/Sequence: RUNNING->IDLE"}));
}

TEST(SequenceWithMemory, FailureKeepsIndexSoTheFailedChildIsRetried) {
  Harness h(tree_xml("<SequenceWithMemory>" + S("a", "SUCCESS") + S("b", "FAILURE;SUCCESS") + S("c", "SUCCESS") +
                     "</SequenceWithMemory>"));
  // `a` succeeds synchronously: RUNNING and a wake-up (wake_up_test.cpp); `b` fails next tick.
  const RunResult first = h.run();
  EXPECT_EQ(first.status, NodeStatus::kFailure);
  EXPECT_EQ(first.ticks, 2);
  // haltChild(i) for i >= current: `a` keeps SUCCESS.
  EXPECT_EQ(h.take(), (Lines{"T/SequenceWithMemory: IDLE->RUNNING", "T/SequenceWithMemory/a: IDLE->SUCCESS",
                             "T/SequenceWithMemory/b: IDLE->FAILURE", "T/SequenceWithMemory/b: FAILURE->IDLE",
                             "T/SequenceWithMemory: RUNNING->FAILURE", "T/SequenceWithMemory: FAILURE->IDLE"}));
  EXPECT_EQ(h.run().status, NodeStatus::kSuccess);
  EXPECT_EQ(h.take(), (Lines{"T/SequenceWithMemory: IDLE->RUNNING", "T/SequenceWithMemory/b: IDLE->SUCCESS",
                             "T/SequenceWithMemory/c: IDLE->SUCCESS", "T/SequenceWithMemory/a: SUCCESS->IDLE",
                             "T/SequenceWithMemory/b: SUCCESS->IDLE", "T/SequenceWithMemory/c: SUCCESS->IDLE",
                             "T/SequenceWithMemory: RUNNING->SUCCESS", "T/SequenceWithMemory: SUCCESS->IDLE"}));
}

TEST(SequenceWithMemory, HaltKeepsTheIndex) {
  Harness h(tree_xml("<SequenceWithMemory>" + S("a", "SUCCESS;FAILURE") + S("b", "RUNNING;SUCCESS") +
                     "</SequenceWithMemory>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);  // `a` done (wake-up)
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);  // `b` running
  h.tree().halt();
  h.take();
  // `a` would fail if ticked again; the memory skips it.
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  const Lines l = h.take();
  ASSERT_GE(l.size(), 2u);
  EXPECT_EQ(l[1], "T/SequenceWithMemory/b: IDLE->SUCCESS");
}

TEST(ReactiveSequence, ConditionFailureHaltsTheRunningAction) {
  Harness h(tree_xml("<ReactiveSequence>" + S("cond", "SUCCESS;SUCCESS;FAILURE") + S("act", "RUNNING") +
                     "</ReactiveSequence>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  // On RUNNING every other child is halted/reset, so `cond` goes back to IDLE.
  EXPECT_EQ(h.take(), (Lines{"T/ReactiveSequence: IDLE->RUNNING", "T/ReactiveSequence/cond: IDLE->SUCCESS",
                             "T/ReactiveSequence/act: IDLE->RUNNING", "T/ReactiveSequence/cond: SUCCESS->IDLE"}));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.take(), (Lines{"T/ReactiveSequence/cond: IDLE->SUCCESS", "T/ReactiveSequence/cond: SUCCESS->IDLE"}));
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
  EXPECT_EQ(h.take(), (Lines{"T/ReactiveSequence/cond: IDLE->FAILURE", "T/ReactiveSequence/cond: FAILURE->IDLE",
                             "T/ReactiveSequence/act: RUNNING->IDLE", "T/ReactiveSequence: RUNNING->FAILURE",
                             "T/ReactiveSequence: FAILURE->IDLE"}));
}

TEST(ReactiveSequence, EarlierChildRunningHaltsLaterRunningChild) {
  Harness h(tree_xml("<ReactiveSequence>" + S("a", "SUCCESS;RUNNING;SUCCESS") + S("b", "RUNNING;SUCCESS") +
                     "</ReactiveSequence>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  h.take();
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.take(), (Lines{"T/ReactiveSequence/a: IDLE->RUNNING", "T/ReactiveSequence/b: RUNNING->IDLE"}));
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(h.take(), (Lines{"T/ReactiveSequence/a: RUNNING->SUCCESS", "T/ReactiveSequence/b: IDLE->SUCCESS",
                             "T/ReactiveSequence/a: SUCCESS->IDLE", "T/ReactiveSequence/b: SUCCESS->IDLE",
                             "T/ReactiveSequence: RUNNING->SUCCESS", "T/ReactiveSequence: SUCCESS->IDLE"}));
}

TEST(ReactiveSequence, AllSkipped) {
  Harness h(tree_xml("<ReactiveSequence><AlwaysSuccess _skipIf=\"true\"/></ReactiveSequence>"));
  EXPECT_EQ(h.tick(), NodeStatus::kSkipped);
}

TEST(Fallback, FirstSuccessWins) {
  Harness h(tree_xml("<Fallback>" + S("a", "FAILURE") + S("b", "RUNNING;SUCCESS") + S("c", "SUCCESS") + "</Fallback>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.take(),
            (Lines{"T/Fallback: IDLE->RUNNING", "T/Fallback/a: IDLE->FAILURE", "T/Fallback/b: IDLE->RUNNING"}));
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  // Resumes at `b` (does not re-tick `a`).
  EXPECT_EQ(h.take(),
            (Lines{"T/Fallback/b: RUNNING->SUCCESS", "T/Fallback/a: FAILURE->IDLE", "T/Fallback/b: SUCCESS->IDLE",
                   "T/Fallback: RUNNING->SUCCESS", "T/Fallback: SUCCESS->IDLE"}));
}

TEST(Fallback, AllFail) {
  Harness h(tree_xml("<Fallback>" + S("a", "FAILURE") + S("b", "FAILURE") + "</Fallback>"));
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
  EXPECT_EQ(h.take(), (Lines{"T/Fallback: IDLE->RUNNING", "T/Fallback/a: IDLE->FAILURE", "T/Fallback/b: IDLE->FAILURE",
                             "T/Fallback/a: FAILURE->IDLE", "T/Fallback/b: FAILURE->IDLE",
                             "T/Fallback: RUNNING->FAILURE", "T/Fallback: FAILURE->IDLE"}));
}

TEST(Fallback, AllSkipped) {
  Harness h(tree_xml("<Fallback><AlwaysFailure _skipIf=\"true\"/></Fallback>"));
  EXPECT_EQ(h.tick(), NodeStatus::kSkipped);
}

TEST(ReactiveFallback, ConditionSuccessHaltsTheRunningAction) {
  Harness h(tree_xml("<ReactiveFallback>" + S("cond", "FAILURE;FAILURE;SUCCESS") + S("act", "RUNNING") +
                     "</ReactiveFallback>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.take(), (Lines{"T/ReactiveFallback: IDLE->RUNNING", "T/ReactiveFallback/cond: IDLE->FAILURE",
                             "T/ReactiveFallback/act: IDLE->RUNNING", "T/ReactiveFallback/cond: FAILURE->IDLE"}));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  h.take();
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(h.take(), (Lines{"T/ReactiveFallback/cond: IDLE->SUCCESS", "T/ReactiveFallback/cond: SUCCESS->IDLE",
                             "T/ReactiveFallback/act: RUNNING->IDLE", "T/ReactiveFallback: RUNNING->SUCCESS",
                             "T/ReactiveFallback: SUCCESS->IDLE"}));
}

TEST(ReactiveFallback, AllFail) {
  Harness h(tree_xml("<ReactiveFallback>" + S("a", "FAILURE") + S("b", "FAILURE") + "</ReactiveFallback>"));
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
}

TEST(Parallel, AllMustSucceedByDefault) {
  Harness h(tree_xml("<Parallel>" + S("a", "RUNNING;SUCCESS") + S("b", "SUCCESS") + "</Parallel>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.take(),
            (Lines{"T/Parallel: IDLE->RUNNING", "T/Parallel/a: IDLE->RUNNING", "T/Parallel/b: IDLE->SUCCESS"}));
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  // `b` completed already and is not ticked again.
  EXPECT_EQ(h.take(),
            (Lines{"T/Parallel/a: RUNNING->SUCCESS", "T/Parallel/a: SUCCESS->IDLE", "T/Parallel/b: SUCCESS->IDLE",
                   "T/Parallel: RUNNING->SUCCESS", "T/Parallel: SUCCESS->IDLE"}));
}

TEST(Parallel, FailureHaltsRunningSibling) {
  Harness h(tree_xml("<Parallel>" + S("a", "RUNNING") + S("b", "FAILURE") + "</Parallel>"));
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
  EXPECT_EQ(h.take(), (Lines{"T/Parallel: IDLE->RUNNING", "T/Parallel/a: IDLE->RUNNING", "T/Parallel/b: IDLE->FAILURE",
                             "T/Parallel/a: RUNNING->IDLE", "T/Parallel/b: FAILURE->IDLE",
                             "T/Parallel: RUNNING->FAILURE", "T/Parallel: FAILURE->IDLE"}));
}

TEST(Parallel, SuccessThresholdStopsEarlyAndHaltsOthers) {
  Harness h(tree_xml("<Parallel success_count=\"1\">" + S("a", "RUNNING") + S("b", "SUCCESS") + S("c", "RUNNING") +
                     "</Parallel>"));
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  // The threshold is checked after each child: `c` is never ticked.
  EXPECT_EQ(h.take(), (Lines{"T/Parallel: IDLE->RUNNING", "T/Parallel/a: IDLE->RUNNING", "T/Parallel/b: IDLE->SUCCESS",
                             "T/Parallel/a: RUNNING->IDLE", "T/Parallel/b: SUCCESS->IDLE",
                             "T/Parallel: RUNNING->SUCCESS", "T/Parallel: SUCCESS->IDLE"}));
}

TEST(Parallel, FailureCountTwo) {
  Harness h(tree_xml("<Parallel success_count=\"3\" failure_count=\"2\">" + S("a", "FAILURE") +
                     S("b", "RUNNING;FAILURE") + S("c", "RUNNING") + "</Parallel>"));
  // success_count 3 of 3: the first failure already makes success impossible.
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
}

TEST(Parallel, ThresholdAboveChildrenThrows) {
  Harness h(tree_xml("<Parallel success_count=\"3\">" + S("a", "SUCCESS") + "</Parallel>"));
  EXPECT_THROW(h.tick(), std::logic_error);
}

TEST(ParallelAll, WaitsForAllAndCountsFailures) {
  Harness h(tree_xml("<ParallelAll>" + S("a", "RUNNING;FAILURE") + S("b", "SUCCESS") + "</ParallelAll>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.take(), (Lines{"T/ParallelAll: IDLE->RUNNING", "T/ParallelAll/a: IDLE->RUNNING",
                             "T/ParallelAll/b: IDLE->SUCCESS"}));
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
  EXPECT_EQ(h.take(), (Lines{"T/ParallelAll/a: RUNNING->FAILURE", "T/ParallelAll/a: FAILURE->IDLE",
                             "T/ParallelAll/b: SUCCESS->IDLE", "T/ParallelAll: RUNNING->FAILURE",
                             "T/ParallelAll: FAILURE->IDLE"}));
}

TEST(ParallelAll, MaxFailuresTwoToleratesOne) {
  Harness h(tree_xml("<ParallelAll max_failures=\"2\">" + S("a", "FAILURE") + S("b", "SUCCESS") + "</ParallelAll>"));
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
}

TEST(IfThenElse, ThenBranchAfterRunningCondition) {
  Harness h(
      tree_xml("<IfThenElse>" + S("c", "RUNNING;SUCCESS") + S("t", "SUCCESS") + S("e", "FAILURE") + "</IfThenElse>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(h.take(),
            (Lines{"T/IfThenElse: IDLE->RUNNING", "T/IfThenElse/c: IDLE->RUNNING", "T/IfThenElse/c: RUNNING->SUCCESS",
                   "T/IfThenElse/t: IDLE->SUCCESS", "T/IfThenElse/c: SUCCESS->IDLE", "T/IfThenElse/t: SUCCESS->IDLE",
                   "T/IfThenElse: RUNNING->SUCCESS", "T/IfThenElse: SUCCESS->IDLE"}));
}

TEST(IfThenElse, ElseBranch) {
  Harness h(tree_xml("<IfThenElse>" + S("c", "FAILURE") + S("t", "SUCCESS") + S("e", "FAILURE") + "</IfThenElse>"));
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
  EXPECT_EQ(h.take(),
            (Lines{"T/IfThenElse: IDLE->RUNNING", "T/IfThenElse/c: IDLE->FAILURE", "T/IfThenElse/e: IDLE->FAILURE",
                   "T/IfThenElse/c: FAILURE->IDLE", "T/IfThenElse/e: FAILURE->IDLE", "T/IfThenElse: RUNNING->FAILURE",
                   "T/IfThenElse: FAILURE->IDLE"}));
}

TEST(IfThenElse, TwoChildrenFailingConditionIsNotReset) {
  // BT.CPP returns the condition's FAILURE without resetChildren(): `c` stays FAILURE.
  Harness h(tree_xml("<IfThenElse>" + S("c", "FAILURE;SUCCESS") + "<AlwaysSuccess/></IfThenElse>"));
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
  EXPECT_EQ(h.take(), (Lines{"T/IfThenElse: IDLE->RUNNING", "T/IfThenElse/c: IDLE->FAILURE",
                             "T/IfThenElse: RUNNING->FAILURE", "T/IfThenElse: FAILURE->IDLE"}));
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(h.take(), (Lines{"T/IfThenElse: IDLE->RUNNING", "T/IfThenElse/c: FAILURE->SUCCESS",
                             "T/IfThenElse/AlwaysSuccess: IDLE->SUCCESS", "T/IfThenElse/c: SUCCESS->IDLE",
                             "T/IfThenElse/AlwaysSuccess: SUCCESS->IDLE", "T/IfThenElse: RUNNING->SUCCESS",
                             "T/IfThenElse: SUCCESS->IDLE"}));
}

TEST(WhileDoElse, ConditionReevaluatedEveryTickHaltsDoBranch) {
  Harness h(tree_xml("<WhileDoElse>" + S("c", "SUCCESS;SUCCESS;FAILURE") + S("do", "RUNNING") + S("else", "SUCCESS") +
                     "</WhileDoElse>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.take(), (Lines{"T/WhileDoElse: IDLE->RUNNING", "T/WhileDoElse/c: IDLE->SUCCESS",
                             "T/WhileDoElse/do: IDLE->RUNNING"}));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.take(), Lines{});  // `c` stays SUCCESS (not reset while RUNNING): no transition
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(h.take(), (Lines{"T/WhileDoElse/c: SUCCESS->FAILURE", "T/WhileDoElse/do: RUNNING->IDLE",
                             "T/WhileDoElse/else: IDLE->SUCCESS", "T/WhileDoElse/c: FAILURE->IDLE",
                             "T/WhileDoElse/else: SUCCESS->IDLE", "T/WhileDoElse: RUNNING->SUCCESS",
                             "T/WhileDoElse: SUCCESS->IDLE"}));
}

TEST(WhileDoElse, TwoChildrenFalseConditionFails) {
  Harness h(tree_xml("<WhileDoElse>" + S("c", "FAILURE") + S("do", "RUNNING") + "</WhileDoElse>"));
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
}

}  // namespace
}  // namespace c2f::bt::testing
