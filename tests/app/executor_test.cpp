// The executor loop: ticks, clock, between-ticks hook, tick budget, halting.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

#include "app/executor.hpp"
#include "bt/factory.hpp"

namespace c2f::app {
namespace {

struct Fixture {
  explicit Fixture(const std::string& body) : clock(std::make_shared<bt::ManualClock>()) {
    factory.set_clock(clock);
    tree = std::make_unique<bt::Tree>(factory.create_tree_from_text(
        "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\"><BehaviorTree ID=\"Main\">" + body +
            "</BehaviorTree></root>",
        "executor_test.xml"));
  }
  bt::Factory factory;
  std::shared_ptr<bt::ManualClock> clock;
  std::unique_ptr<bt::Tree> tree;
};

TEST(Executor, TicksUntilDoneCallingTheHookBetweenTicks) {
  Fixture f("<Scripted statuses=\"RUNNING;RUNNING;SUCCESS\"/>");
  ExecutorOptions options;
  options.tick_period_s = 0.05;
  Executor executor(*f.tree, f.clock, options);
  std::vector<double> hook_periods;
  std::vector<double> hook_times;
  executor.set_between_ticks([&](double period_s) {
    hook_periods.push_back(period_s);
    hook_times.push_back(f.clock->now_s());  // before the clock advances
  });
  const ExecutionResult r = executor.run();
  EXPECT_EQ(r.status, bt::NodeStatus::kSuccess);
  EXPECT_EQ(r.ticks, 3);
  EXPECT_FALSE(r.hit_tick_limit);
  EXPECT_NEAR(r.end_time_s, 0.10, 1e-12);
  EXPECT_EQ(hook_periods, (std::vector<double>{0.05, 0.05}));
  ASSERT_EQ(hook_times.size(), 2u);
  EXPECT_NEAR(hook_times[0], 0.0, 1e-12);
  EXPECT_NEAR(hook_times[1], 0.05, 1e-12);
}

TEST(Executor, TickBudgetHaltsARunningTree) {
  Fixture f("<Scripted statuses=\"RUNNING\"/>");
  ExecutorOptions options;
  options.max_ticks = 4;
  const ExecutionResult r = Executor(*f.tree, f.clock, options).run();
  EXPECT_EQ(r.status, bt::NodeStatus::kRunning);
  EXPECT_EQ(r.ticks, 4);
  EXPECT_TRUE(r.hit_tick_limit);
  EXPECT_EQ(f.tree->root_node().status(), bt::NodeStatus::kIdle);  // halted
}

// Repeat over a synchronous child returns RUNNING between cycles and asks for a wake-up: the
// executor ticks again at once, neither calling the hook nor advancing the clock, and counts
// every tick as BT.CPP's tickExactlyOnce loop does.
TEST(Executor, WakeUpTicksAtOnceWithoutAdvancingTheClock) {
  Fixture f(
      "<Sequence><Repeat num_cycles=\"3\"><AlwaysSuccess/></Repeat><Scripted statuses=\"RUNNING;SUCCESS\"/>"
      "</Sequence>");
  ExecutorOptions options;
  options.tick_period_s = 0.05;
  Executor executor(*f.tree, f.clock, options);
  int hook_calls = 0;
  executor.set_between_ticks([&](double) { ++hook_calls; });
  const ExecutionResult r = executor.run();
  EXPECT_EQ(r.status, bt::NodeStatus::kSuccess);
  EXPECT_EQ(r.ticks, 4);  // 2 wake-up ticks inside Repeat, then Scripted RUNNING, SUCCESS
  EXPECT_EQ(r.wake_up_ticks, 2);
  EXPECT_EQ(hook_calls, 1);  // only between the RUNNING tick and the last one
  EXPECT_NEAR(r.end_time_s, 0.05, 1e-12);
}

TEST(Executor, WakeUpTicksCountAgainstTheBudget) {
  Fixture f("<Repeat num_cycles=\"-1\"><AlwaysSuccess/></Repeat>");
  ExecutorOptions options;
  options.max_ticks = 30;
  const ExecutionResult r = Executor(*f.tree, f.clock, options).run();
  EXPECT_EQ(r.ticks, 30);
  EXPECT_EQ(r.wake_up_ticks, 29);
  EXPECT_TRUE(r.hit_tick_limit);
  EXPECT_NEAR(r.end_time_s, 0.0, 1e-12);
}

TEST(Executor, ZeroTicksAndBadOptions) {
  Fixture f("<AlwaysSuccess/>");
  ExecutorOptions options;
  options.max_ticks = 0;
  const ExecutionResult r = Executor(*f.tree, f.clock, options).run();
  EXPECT_EQ(r.ticks, 0);
  EXPECT_EQ(r.status, bt::NodeStatus::kIdle);
  options.tick_period_s = 0.0;
  EXPECT_THROW(Executor(*f.tree, f.clock, options), std::invalid_argument);
  EXPECT_THROW(Executor(*f.tree, nullptr, ExecutorOptions{}), std::invalid_argument);
}

TEST(Executor, NodeErrorsPropagateAfterHalting) {
  Fixture f("<Sequence><Scripted statuses=\"RUNNING;SUCCESS\"/><Script code=\"y := missing\"/></Sequence>");
  Executor executor(*f.tree, f.clock, ExecutorOptions{});
  EXPECT_THROW(executor.run(), std::exception);
  EXPECT_EQ(f.tree->root_node().status(), bt::NodeStatus::kIdle);
}

TEST(Executor, ATickThatThrowsKeepsTheTicksAndTimeReached) {
  // Ticks 1 and 2: RUNNING; tick 3: the Scripted node succeeds and the Script throws.
  Fixture f("<Sequence><Scripted statuses=\"RUNNING;RUNNING;SUCCESS\"/><Script code=\"y := missing\"/></Sequence>");
  ExecutorOptions options;
  options.tick_period_s = 0.05;
  Executor executor(*f.tree, f.clock, options);
  EXPECT_THROW(executor.run(), std::exception);
  EXPECT_EQ(executor.progress().ticks, 3);
  EXPECT_NEAR(executor.progress().end_time_s, 0.10, 1e-12);
  EXPECT_EQ(executor.progress().status, bt::NodeStatus::kRunning);  // tick 2's, the last that returned
  EXPECT_FALSE(executor.progress().hit_tick_limit);
}

TEST(Executor, AHookThatThrowsKeepsTheTicksDoneBeforeIt) {
  Fixture f("<Scripted statuses=\"RUNNING\"/>");
  ExecutorOptions options;
  options.tick_period_s = 0.02;
  Executor executor(*f.tree, f.clock, options);
  int calls = 0;
  executor.set_between_ticks([&](double) {
    if (++calls == 4) throw std::runtime_error("the robot faulted");
  });
  EXPECT_THROW(executor.run(), std::runtime_error);
  EXPECT_EQ(executor.progress().ticks, 4);  // the hook threw before tick 5
  EXPECT_NEAR(executor.progress().end_time_s, 0.06, 1e-12);
  EXPECT_EQ(f.tree->root_node().status(), bt::NodeStatus::kIdle);  // halted
  // A second run starts from nothing; on success progress() is the result.
  calls = -100;
  options.max_ticks = 2;
  Executor again(*f.tree, f.clock, options);
  const ExecutionResult r = again.run();
  EXPECT_EQ(again.progress().ticks, r.ticks);
  EXPECT_EQ(r.ticks, 2);
}

TEST(Executor, RealtimePacesTicksToTheWallClockThroughTheWaitHook) {
  Fixture f("<Scripted statuses=\"RUNNING;RUNNING;RUNNING;SUCCESS\"/>");
  ExecutorOptions options;
  options.tick_period_s = 0.05;
  options.realtime = true;
  Executor executor(*f.tree, f.clock, options);
  std::vector<std::chrono::steady_clock::time_point> dues;
  executor.set_wait([&](std::chrono::steady_clock::time_point due) {
    dues.push_back(due);
    std::this_thread::sleep_until(due);
  });
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(executor.run().ticks, 4);
  ASSERT_EQ(dues.size(), 3u);  // before every tick but the first
  for (std::size_t i = 1; i < dues.size(); ++i) {
    EXPECT_NEAR(std::chrono::duration<double>(dues[i] - dues[i - 1]).count(), 0.05, 1e-6);
  }
  EXPECT_GE(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(150));
}

TEST(Executor, WithoutRealtimeTheWaitHookIsToldNow) {
  Fixture f("<Scripted statuses=\"RUNNING;SUCCESS\"/>");
  ExecutorOptions options;
  options.tick_period_s = 10.0;  // would take 10 s if paced
  Executor executor(*f.tree, f.clock, options);
  int waits = 0;
  executor.set_wait([&](std::chrono::steady_clock::time_point due) {
    ++waits;
    EXPECT_LE(due, std::chrono::steady_clock::now());
  });
  EXPECT_EQ(executor.run().status, bt::NodeStatus::kSuccess);
  EXPECT_EQ(waits, 1);
  EXPECT_DOUBLE_EQ(f.clock->now_s(), 10.0);
}

}  // namespace
}  // namespace c2f::app
