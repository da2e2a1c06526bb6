#include "control/pid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace c2f::control {

double Pid::update(double error, double dt_s) {
  if (!(dt_s > 0) || !std::isfinite(dt_s)) {
    throw std::invalid_argument("Pid::update: dt must be positive and finite");
  }
  if (!std::isfinite(error)) throw std::invalid_argument("Pid::update: error is not finite");
  const double e = std::clamp(error, -gains_.error_clamp, gains_.error_clamp);
  integral_ = std::clamp(integral_ + e * dt_s, -gains_.integral_clamp, gains_.integral_clamp);
  if (has_previous_) {
    const double raw = (e - previous_error_) / dt_s;
    const double alpha = dt_s / (gains_.derivative_tau_s + dt_s);
    derivative_ += alpha * (raw - derivative_);
  }
  previous_error_ = e;
  has_previous_ = true;
  const double u = gains_.kp * e + gains_.ki * integral_ + gains_.kd * derivative_;
  return std::clamp(u, -gains_.output_clamp, gains_.output_clamp);
}

void Pid::reset() {
  integral_ = 0;
  previous_error_ = 0;
  derivative_ = 0;
  has_previous_ = false;
}

}  // namespace c2f::control
