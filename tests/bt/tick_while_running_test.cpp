// Tree::tick_while_running (BT.CPP tickWhileRunning): ticks until the root stops RUNNING or the
// budget is spent, pauses between ticks but not after a wake-up request, counts a tick that
// throws, and leaves the halting to the caller.
#include <gtest/gtest.h>

#include <stdexcept>

#include "bt_test_util.hpp"

namespace c2f::bt::testing {
namespace {

TEST(TickWhileRunning, TicksUntilDonePausingBetweenTicks) {
  Harness h(tree_xml("<Scripted statuses=\"RUNNING;RUNNING;SUCCESS\"/>"));
  int pauses = 0;
  TickProgress progress;
  EXPECT_EQ(h.tree().tick_while_running([&] { ++pauses; }, -1, progress), NodeStatus::kSuccess);
  EXPECT_EQ(progress.ticks, 3);
  EXPECT_EQ(progress.wake_up_ticks, 0);
  EXPECT_EQ(progress.status, NodeStatus::kSuccess);
  EXPECT_EQ(pauses, 2);
}

TEST(TickWhileRunning, NoPauseAfterAWakeUpRequest) {
  // Repeat over a synchronous child asks for a wake-up after each of its first two cycles.
  Harness h(tree_xml("<Repeat num_cycles=\"3\"><AlwaysSuccess/></Repeat>"));
  int pauses = 0;
  TickProgress progress;
  EXPECT_EQ(h.tree().tick_while_running([&] { ++pauses; }, -1, progress), NodeStatus::kSuccess);
  EXPECT_EQ(progress.ticks, 3);
  EXPECT_EQ(progress.wake_up_ticks, 2);
  EXPECT_EQ(pauses, 0);
}

TEST(TickWhileRunning, StopsAtTheBudgetStillRunningAndDoesNotHalt) {
  Harness h(tree_xml("<Scripted statuses=\"RUNNING;RUNNING;RUNNING;SUCCESS\"/>"));
  TickProgress progress;
  EXPECT_EQ(h.tree().tick_while_running({}, 2, progress), NodeStatus::kRunning);
  EXPECT_EQ(progress.ticks, 2);
  EXPECT_EQ(h.tree().root_node().status(), NodeStatus::kRunning);  // halting is the caller's
  EXPECT_EQ(h.tree().tick_while_running({}, 0, progress), NodeStatus::kIdle);
  EXPECT_EQ(progress.ticks, 0);
}

TEST(TickWhileRunning, ATickThatThrowsIsCountedAndTheStatusBeforeItKept) {
  Harness h(
      tree_xml("<Sequence><Scripted statuses=\"RUNNING;RUNNING;SUCCESS\"/><Script code=\"y := missing\"/>"
               "</Sequence>"));
  TickProgress progress;
  EXPECT_ANY_THROW(h.tree().tick_while_running({}, -1, progress));
  EXPECT_EQ(progress.ticks, 3);
  EXPECT_EQ(progress.status, NodeStatus::kRunning);
  h.tree().halt();
}

TEST(TickWhileRunning, AThrowFromThePausePropagatesBeforeTheNextTick) {
  Harness h(tree_xml("<Scripted statuses=\"RUNNING;RUNNING;SUCCESS\"/>"));
  TickProgress progress;
  EXPECT_THROW(h.tree().tick_while_running([] { throw std::runtime_error("stop"); }, -1, progress), std::runtime_error);
  EXPECT_EQ(progress.ticks, 1);
  h.tree().halt();
}

}  // namespace
}  // namespace c2f::bt::testing
