#include "robot/mg400/speed.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace c2f::robot::mg400 {

LinearSpeedPlan plan_linear_speed(double requested_m_s, double full_scale_m_s, int speed_factor_percent,
                                  double max_relative_rounding) {
  LinearSpeedPlan plan;
  const double step_mm_s = 10.0 * full_scale_m_s;  // 1 % of the full scale, in mm/s
  const double requested_mm_s = 1000.0 * requested_m_s;
  const long ratio = std::lround(requested_mm_s / step_mm_s);
  plan.speed_ratio_percent = static_cast<int>(std::clamp(ratio, 1L, 100L));
  plan.effective_m_s = full_scale_m_s * plan.speed_ratio_percent / 100.0 * speed_factor_percent / 100.0;
  if (ratio > 100) {
    plan.refusal = fmt::format(
        "speed = {:.1f} mm/s is above the controller's full scale ({:.1f} mm/s at SpeedL=100, "
        "--full-speed-mm-s)",
        requested_mm_s, 100 * step_mm_s);
    return plan;
  }
  const double represented_mm_s = plan.speed_ratio_percent * step_mm_s;
  if (ratio < 1 || std::abs(represented_mm_s - requested_mm_s) > max_relative_rounding * requested_mm_s) {
    plan.refusal = fmt::format(
        "speed = {:.1f} mm/s cannot be represented: the controller's linear speed comes in 1 % steps of {:.1f} mm/s "
        "(SpeedL=1..100 of --full-speed-mm-s {:.0f}), and the nearest, {:.1f} mm/s, is more than {:.0f} % off",
        requested_mm_s, step_mm_s, 100 * step_mm_s, std::max(1L, ratio) * step_mm_s, 100 * max_relative_rounding);
  }
  return plan;
}

int speed_factor_from_scaling(double s) {
  if (!std::isfinite(s) || s <= 0 || s > 100) return 0;
  const double percent = s <= 1.0 ? 100.0 * s : s;
  return std::clamp(static_cast<int>(std::lround(percent)), 1, 100);
}

int feedback_period_ms_for_port(int port) {
  if (port == 30005) return 200;
  if (port == 30006) return 50;
  return 8;
}

int feedback_silence_limit_ms(int period_ms) { return std::max(100, 3 * period_ms); }

}  // namespace c2f::robot::mg400
