#include "app/executor.hpp"

#include <stdexcept>
#include <thread>

namespace c2f::app {

Executor::Executor(bt::Tree& tree, std::shared_ptr<bt::ManualClock> clock, ExecutorOptions options)
    : tree_(tree), clock_(std::move(clock)), options_(options) {
  if (!clock_) throw std::invalid_argument("Executor needs a clock");
  if (!(options_.tick_period_s > 0.0)) throw std::invalid_argument("the tick period must be > 0");
  if (options_.max_ticks && *options_.max_ticks < 0) throw std::invalid_argument("max ticks must be >= 0");
}

void Executor::wait_for_tick(std::chrono::steady_clock::time_point wall_start, std::int64_t tick) const {
  if (!options_.realtime && !wait_) return;
  using Duration = std::chrono::steady_clock::duration;
  const auto due = options_.realtime ? wall_start + std::chrono::duration_cast<Duration>(std::chrono::duration<double>(
                                                        options_.tick_period_s * static_cast<double>(tick)))
                                     : std::chrono::steady_clock::now();
  if (wait_) {
    wait_(due);
  } else {
    std::this_thread::sleep_until(due);
  }
}

ExecutionResult Executor::run() {
  ExecutionResult& result = progress_;
  result = ExecutionResult{};
  const auto wall_start = std::chrono::steady_clock::now();
  bt::TickProgress ticks;
  const auto copy_progress = [&] {
    result.status = ticks.status;
    result.ticks = ticks.ticks;
    result.wake_up_ticks = ticks.wake_up_ticks;
    result.end_time_s = clock_->now_s();
  };
  const auto pause = [&] {
    if (between_ticks_) between_ticks_(options_.tick_period_s);
    clock_->advance(options_.tick_period_s);
    wait_for_tick(wall_start, ticks.ticks - ticks.wake_up_ticks);  // periods the clock has advanced
  };
  try {
    tree_.tick_while_running(pause, options_.max_ticks.value_or(-1), ticks);
  } catch (...) {
    copy_progress();
    tree_.halt();
    throw;
  }
  copy_progress();
  result.hit_tick_limit = result.status == bt::NodeStatus::kRunning;
  if (result.hit_tick_limit && options_.halt_if_running) tree_.halt();
  return result;
}

}  // namespace c2f::app
