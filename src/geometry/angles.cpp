#include "geometry/angles.hpp"

#include <cmath>

#include "geometry/units.hpp"

namespace c2f::geometry {

double wrap_to_period(double angle_rad, double period_rad) {
  double wrapped = std::fmod(angle_rad, period_rad);
  if (wrapped <= -period_rad / 2) wrapped += period_rad;
  if (wrapped > period_rad / 2) wrapped -= period_rad;
  return wrapped;
}

double wrap_angle(double angle_rad) { return wrap_to_period(angle_rad, 2 * kPi); }

std::optional<double> symmetric_angle_error(double a_rad, double b_rad, SymmetryPeriod period) {
  if (!period) return std::nullopt;
  return wrap_to_period(a_rad - b_rad, *period);
}

}  // namespace c2f::geometry
