#include "robot/mg400/safety.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "geometry/units.hpp"

namespace c2f::robot::mg400 {
namespace {

using geometry::m_to_mm;
using geometry::rad_to_deg;

std::string check_range(const char* name, double value, double lo, double hi, bool angle) {
  const auto show = [angle](double v) { return angle ? rad_to_deg(v) : m_to_mm(v); };
  const char* unit = angle ? "deg" : "mm";
  if (!std::isfinite(value)) return fmt::format("{} is not a finite number", name);
  if (value < lo) {
    return fmt::format("{} = {:.1f} {} is outside the workspace ({} >= {:.1f} {})", name, show(value), unit, name,
                       show(lo), unit);
  }
  if (value > hi) {
    return fmt::format("{} = {:.1f} {} is outside the workspace ({} <= {:.1f} {})", name, show(value), unit, name,
                       show(hi), unit);
  }
  return {};
}

}  // namespace

std::string SafetyLimits::check_pose(const geometry::Pose4& p) const {
  for (const std::string& why :
       {check_range("x", p.x_m, x_min_m, x_max_m, false), check_range("y", p.y_m, y_min_m, y_max_m, false),
        check_range("z", p.z_m, z_min_m, z_max_m, false), check_range("r", p.r_rad, r_min_rad, r_max_rad, true)}) {
    if (!why.empty()) return why;
  }
  const double radius = std::hypot(p.x_m, p.y_m);
  if (radius < radius_min_m) {
    return fmt::format("radius = {:.1f} mm is inside the arm's dead zone (radius >= {:.1f} mm)", m_to_mm(radius),
                       m_to_mm(radius_min_m));
  }
  if (radius > radius_max_m) {
    return fmt::format("radius = {:.1f} mm is beyond the arm's reach (radius <= {:.1f} mm)", m_to_mm(radius),
                       m_to_mm(radius_max_m));
  }
  const double j1 = std::atan2(p.y_m, p.x_m);
  if (std::abs(j1) > j1_max_rad) {
    return fmt::format(
        "J1 = {:.1f} deg (the bearing atan2(y, x)) is outside the base joint's range "
        "(|J1| <= {:.1f} deg)",
        rad_to_deg(j1), rad_to_deg(j1_max_rad));
  }
  return {};
}

std::string SafetyLimits::check_segment(const geometry::Pose4& a, const geometry::Pose4& b) const {
  if (std::string why = check_pose(b); !why.empty()) return why;
  // The box is convex and the outer disc too: the end points decide. The inner dead zone is
  // not convex: the segment's closest approach to the base axis must stay outside it.
  const Eigen::Vector2d pa(a.x_m, a.y_m), pb(b.x_m, b.y_m);
  const Eigen::Vector2d d = pb - pa;
  const double t = d.squaredNorm() > 0 ? std::clamp(-pa.dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  const double closest = (pa + t * d).norm();
  if (closest < radius_min_m) {
    return fmt::format("the straight path passes {:.1f} mm from the base axis (radius >= {:.1f} mm)", m_to_mm(closest),
                       m_to_mm(radius_min_m));
  }
  // Away from the axis the bearing changes monotonically, the short way round: it passes behind
  // the base (through +-180 deg, outside J1's range) iff a's bearing plus the sweep leaves (-pi, pi].
  const double ja = std::atan2(a.y_m, a.x_m);
  const double sweep = std::remainder(std::atan2(b.y_m, b.x_m) - ja, 2 * M_PI);
  if (std::abs(ja) <= j1_max_rad && std::abs(ja + sweep) > M_PI) {
    return fmt::format("the straight path passes behind the base (J1 through 180 deg, |J1| <= {:.1f} deg)",
                       rad_to_deg(j1_max_rad));
  }
  return {};
}

std::string SafetyLimits::check_speed(double speed_m_s) const {
  if (!std::isfinite(speed_m_s) || speed_m_s <= 0) {
    return fmt::format("speed = {} mm/s must be > 0", m_to_mm(speed_m_s));
  }
  if (speed_m_s > max_linear_speed_m_s) {
    return fmt::format("speed = {:.1f} mm/s exceeds the limit ({:.1f} mm/s)", m_to_mm(speed_m_s),
                       m_to_mm(max_linear_speed_m_s));
  }
  return {};
}

std::string SafetyLimits::validate() const {
  if (!(x_min_m < x_max_m)) return "x_min must be < x_max";
  if (!(y_min_m < y_max_m)) return "y_min must be < y_max";
  if (!(z_min_m < z_max_m)) return "z_min must be < z_max";
  if (!(r_min_rad < r_max_rad)) return "r_min must be < r_max";
  if (!(0 <= radius_min_m && radius_min_m < radius_max_m)) return "need 0 <= radius_min < radius_max";
  if (!(max_linear_speed_m_s > 0)) return "max_linear_speed must be > 0";
  if (!(j1_max_rad > 0 && j1_max_rad <= M_PI)) return "j1_max must be in (0, 180] deg";
  return {};
}

}  // namespace c2f::robot::mg400
