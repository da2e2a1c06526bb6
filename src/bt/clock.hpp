#pragma once
// Time as the engine sees it: injected, so Timeout, Delay and Sleep are deterministic under
// simulation and take no wall time.
#include <chrono>

namespace c2f::bt {

/// A monotonic clock in seconds. Implementations must never go backwards.
class Clock {
 public:
  virtual ~Clock() = default;
  virtual double now_s() const = 0;
};

/// A clock that moves only when told to: the executor advances it by the tick period (or the
/// simulator by its step). Starts at `start_s`.
class ManualClock final : public Clock {
 public:
  explicit ManualClock(double start_s = 0.0) : now_s_(start_s) {}
  double now_s() const override { return now_s_; }
  /// Precondition: dt_s >= 0 (negative values are ignored: the clock is monotonic).
  void advance(double dt_s) {
    if (dt_s > 0.0) now_s_ += dt_s;
  }
  /// Precondition: t_s >= now_s() (earlier values are ignored).
  void set(double t_s) {
    if (t_s > now_s_) now_s_ = t_s;
  }

 private:
  double now_s_;
};

/// Wall-clock (std::chrono::steady_clock) time since this object was created.
class SteadyClock final : public Clock {
 public:
  SteadyClock() : start_(std::chrono::steady_clock::now()) {}
  double now_s() const override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace c2f::bt
