#include "sim/arm.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "geometry/units.hpp"

namespace c2f::sim {

using geometry::m_to_mm;
using geometry::Pose4;
using geometry::rad_to_deg;

std::string Workspace::check(const Pose4& p) const {
  if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m) || !std::isfinite(p.z_m) || !std::isfinite(p.r_rad))
    return "pose is not finite";
  const double radius = std::hypot(p.x_m, p.y_m);
  if (radius < radius_min_m)
    return fmt::format("radius {:.1f} mm from the base axis is too close to it (radius >= {:.0f} mm)", m_to_mm(radius),
                       m_to_mm(radius_min_m));
  if (radius > radius_max_m)
    return fmt::format("radius {:.1f} mm from the base axis is outside the workspace (radius <= {:.0f} mm)",
                       m_to_mm(radius), m_to_mm(radius_max_m));
  if (p.z_m < z_min_m)
    return fmt::format("z = {:.1f} mm is outside the workspace (z >= {:.0f} mm)", m_to_mm(p.z_m), m_to_mm(z_min_m));
  if (p.z_m > z_max_m)
    return fmt::format("z = {:.1f} mm is outside the workspace (z <= {:.0f} mm)", m_to_mm(p.z_m), m_to_mm(z_max_m));
  if (p.r_rad < r_min_rad - 1e-12 || p.r_rad > r_max_rad + 1e-12)
    return fmt::format("r = {:.1f} deg is outside the workspace ({:.0f} <= r <= {:.0f} deg)", rad_to_deg(p.r_rad),
                       rad_to_deg(r_min_rad), rad_to_deg(r_max_rad));
  return {};
}

std::string Workspace::check_segment(const Pose4& a, const Pose4& b) const {
  if (auto e = check(b); !e.empty()) return "target " + e;
  // The outer radius and the z/r limits are convex; the inner cylinder is not: find the point of
  // the segment closest to the base axis.
  const Eigen::Vector2d pa(a.x_m, a.y_m), pb(b.x_m, b.y_m);
  const Eigen::Vector2d d = pb - pa;
  const double len2 = d.squaredNorm();
  const double s = len2 > 0 ? std::clamp(-pa.dot(d) / len2, 0.0, 1.0) : 0.0;
  const double closest = (pa + s * d).norm();
  if (closest < radius_min_m - 1e-9)
    return fmt::format("path passes {:.1f} mm from the base axis (radius >= {:.0f} mm)", m_to_mm(closest),
                       m_to_mm(radius_min_m));
  return {};
}

Trapezoid Trapezoid::plan(double distance, double v_max, double a_max) {
  Trapezoid t;
  t.distance = distance;
  t.v_max = v_max;
  t.a_max = a_max;
  if (distance <= 0) return t;
  if (distance >= v_max * v_max / a_max) {
    t.v_peak = v_max;
    t.t_accel = v_max / a_max;
    t.t_cruise = (distance - v_max * v_max / a_max) / v_max;
  } else {
    t.v_peak = std::sqrt(distance * a_max);
    t.t_accel = t.v_peak / a_max;
  }
  return t;
}

double Trapezoid::position(double t) const {
  if (distance <= 0 || t <= 0) return 0;
  const double T = duration();
  if (t >= T) return distance;
  if (t < t_accel) return 0.5 * a_max * t * t;
  const double d_accel = 0.5 * a_max * t_accel * t_accel;
  if (t < t_accel + t_cruise) return d_accel + v_peak * (t - t_accel);
  const double tr = T - t;
  return distance - 0.5 * a_max * tr * tr;
}

double Trapezoid::velocity(double t) const {
  if (distance <= 0 || t <= 0) return 0;
  const double T = duration();
  if (t >= T) return 0;
  if (t < t_accel) return a_max * t;
  if (t < t_accel + t_cruise) return v_peak;
  return a_max * (T - t);
}

Arm::Arm(const ArmSpec& spec, const Pose4& start, Workspace workspace)
    : spec_(spec), workspace_(workspace), pose_(start) {}

robot::CommandResult Arm::reset(const Pose4& pose, double now_s) {
  if (auto e = workspace_.check(pose); !e.empty()) return robot::CommandResult::refused(e);
  pose_ = pose;
  t_ = now_s;
  mode_ = Mode::kIdle;
  fault_.clear();
  return robot::CommandResult::ok();
}

robot::CommandResult Arm::move_linear(const Pose4& target, double speed_m_s, double now_s) {
  update(now_s);
  if (!(speed_m_s > 0) || !std::isfinite(speed_m_s))
    return robot::CommandResult::refused(fmt::format("speed {} mm/s must be > 0", m_to_mm(speed_m_s)));
  if (auto e = workspace_.check_segment(pose_, target); !e.empty()) return robot::CommandResult::refused(e);
  const double v = std::min(speed_m_s, spec_.max_speed_m_s);
  const double L = (target.position() - pose_.position()).norm();
  const double A = std::abs(target.r_rad - pose_.r_rad);
  // One normalised profile s in [0, 1] drives all four axes, so the path is a straight line and
  // every axis respects its own speed and acceleration limits.
  double vs = 1e9, as = 1e9;
  if (L > 0) {
    vs = std::min(vs, v / L);
    as = std::min(as, spec_.max_accel_m_s2 / L);
  }
  if (A > 0) {
    vs = std::min(vs, spec_.max_angular_speed_rad_s / A);
    as = std::min(as, spec_.max_angular_accel_rad_s2 / A);
  }
  fault_.clear();
  start_ = pose_;
  target_ = target;
  t0_ = now_s;
  if (L == 0 && A == 0) {
    profile_ = Trapezoid{};
    mode_ = Mode::kIdle;
    pose_ = target;
    return robot::CommandResult::ok();
  }
  profile_ = Trapezoid::plan(1.0, vs, as);
  mode_ = Mode::kLinear;
  return robot::CommandResult::ok();
}

robot::CommandResult Arm::move_velocity(const robot::Twist4& twist, double now_s) {
  update(now_s);
  if (!std::isfinite(twist.vx_m_s) || !std::isfinite(twist.vy_m_s) || !std::isfinite(twist.vz_m_s) ||
      !std::isfinite(twist.wr_rad_s))
    return robot::CommandResult::refused("twist is not finite");
  Vel4 v{twist.vx_m_s, twist.vy_m_s, twist.vz_m_s, twist.wr_rad_s};
  const double lin = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  if (lin > spec_.max_speed_m_s) {
    const double k = spec_.max_speed_m_s / lin;
    v.x *= k;
    v.y *= k;
    v.z *= k;
  }
  v.r = std::clamp(v.r, -spec_.max_angular_speed_rad_s, spec_.max_angular_speed_rad_s);
  twist_ = current_velocity(now_s);
  twist_target_ = v;
  fault_.clear();
  mode_ = Mode::kVelocity;
  return robot::CommandResult::ok();
}

void Arm::stop(double now_s) {
  update(now_s);
  if (mode_ == Mode::kIdle) return;
  stop_v0_ = current_velocity(now_s);
  const double lin = std::sqrt(stop_v0_.x * stop_v0_.x + stop_v0_.y * stop_v0_.y + stop_v0_.z * stop_v0_.z);
  stop_duration_ = std::max(lin / spec_.max_accel_m_s2, std::abs(stop_v0_.r) / spec_.max_angular_accel_rad_s2);
  start_ = pose_;
  t0_ = now_s;
  mode_ = stop_duration_ > 0 ? Mode::kStopping : Mode::kIdle;
}

Arm::Vel4 Arm::current_velocity(double t) const {
  switch (mode_) {
    case Mode::kIdle: return {};
    case Mode::kVelocity: return twist_;
    case Mode::kLinear: {
      const double sd = profile_.velocity(t - t0_);
      return {sd * (target_.x_m - start_.x_m), sd * (target_.y_m - start_.y_m), sd * (target_.z_m - start_.z_m),
              sd * (target_.r_rad - start_.r_rad)};
    }
    case Mode::kStopping: {
      const double k = std::max(0.0, 1.0 - (t - t0_) / stop_duration_);
      return {stop_v0_.x * k, stop_v0_.y * k, stop_v0_.z * k, stop_v0_.r * k};
    }
  }
  return {};
}

Pose4 Arm::linear_pose(double t) const {
  const double s = profile_.position(t - t0_);
  return {start_.x_m + s * (target_.x_m - start_.x_m), start_.y_m + s * (target_.y_m - start_.y_m),
          start_.z_m + s * (target_.z_m - start_.z_m), start_.r_rad + s * (target_.r_rad - start_.r_rad)};
}

void Arm::update(double t_s) {
  if (t_s <= t_) return;
  const double dt = t_s - t_;
  switch (mode_) {
    case Mode::kIdle: break;
    case Mode::kLinear:
      if (t_s - t0_ >= profile_.duration()) {
        pose_ = target_;
        mode_ = Mode::kIdle;
      } else {
        pose_ = linear_pose(t_s);
      }
      break;
    case Mode::kStopping: {
      const double tau = std::min(t_s - t0_, stop_duration_);
      const double f = tau - tau * tau / (2 * stop_duration_);
      pose_ = {start_.x_m + stop_v0_.x * f, start_.y_m + stop_v0_.y * f, start_.z_m + stop_v0_.z * f,
               start_.r_rad + stop_v0_.r * f};
      if (t_s - t0_ >= stop_duration_) mode_ = Mode::kIdle;
      break;
    }
    case Mode::kVelocity: {
      // Ramp toward the target twist within the acceleration limits, then integrate.
      const double dvx = twist_target_.x - twist_.x, dvy = twist_target_.y - twist_.y, dvz = twist_target_.z - twist_.z;
      const double dv = std::sqrt(dvx * dvx + dvy * dvy + dvz * dvz);
      const double k = dv > 0 ? std::min(1.0, spec_.max_accel_m_s2 * dt / dv) : 0.0;
      const Vel4 prev = twist_;
      twist_.x += dvx * k;
      twist_.y += dvy * k;
      twist_.z += dvz * k;
      const double dr = twist_target_.r - twist_.r;
      twist_.r += std::clamp(dr, -spec_.max_angular_accel_rad_s2 * dt, spec_.max_angular_accel_rad_s2 * dt);
      const Pose4 next{pose_.x_m + 0.5 * (prev.x + twist_.x) * dt, pose_.y_m + 0.5 * (prev.y + twist_.y) * dt,
                       pose_.z_m + 0.5 * (prev.z + twist_.z) * dt, pose_.r_rad + 0.5 * (prev.r + twist_.r) * dt};
      if (auto e = workspace_.check(next); !e.empty()) {
        fault_ = "velocity mode stopped at the workspace boundary: " + e;
        twist_ = {};
        mode_ = Mode::kIdle;
      } else {
        pose_ = next;
        const bool at_rest = twist_target_.x == 0 && twist_target_.y == 0 && twist_target_.z == 0 &&
                             twist_target_.r == 0 && twist_.x == 0 && twist_.y == 0 && twist_.z == 0 && twist_.r == 0;
        if (at_rest) mode_ = Mode::kIdle;
      }
      break;
    }
  }
  t_ = t_s;
}

}  // namespace c2f::sim
