#pragma once
// A discrete PID controller as a value type: copy it to fork its state, reset() to start over.
#include <limits>

namespace c2f::control {

/// Gains and limits of a PID. Units follow the loop: u = kp e + ki ∫e dt + kd de/dt.
struct PidGains {
  double kp = 0;
  double ki = 0;
  double kd = 0;
  /// |e| is clamped to this before use (limits the effect of outliers).
  double error_clamp = std::numeric_limits<double>::infinity();
  /// |∫e dt| is clamped to this (anti-windup).
  double integral_clamp = std::numeric_limits<double>::infinity();
  /// Time constant (s) of the first-order low-pass filter on the derivative; 0 = unfiltered.
  double derivative_tau_s = 0;
  /// |u| is clamped to this.
  double output_clamp = std::numeric_limits<double>::infinity();
};

class Pid {
 public:
  Pid() = default;
  explicit Pid(const PidGains& gains) : gains_(gains) {}

  /// One control step with explicit sample time `dt_s` (> 0, finite; otherwise
  /// std::invalid_argument). The derivative term is zero on the first step after a reset.
  double update(double error, double dt_s);
  /// Forgets the integral, the previous error and the filtered derivative.
  void reset();

  const PidGains& gains() const { return gains_; }
  double integral() const { return integral_; }
  double filtered_derivative() const { return derivative_; }

 private:
  PidGains gains_;
  double integral_ = 0;
  double previous_error_ = 0;
  double derivative_ = 0;
  bool has_previous_ = false;
};

}  // namespace c2f::control
