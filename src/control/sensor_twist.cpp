#include "control/sensor_twist.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace c2f::control {

SensorMove fraction_of_move(const SensorMove& move, const SensorMoveClamps& clamps, double fraction) {
  const SensorMove m = clamp_move(move, clamps);
  return {fraction * m.forward_m, fraction * m.normal_m, fraction * m.lateral_m, fraction * m.yaw_rad};
}

FlangeTwist flange_twist_for_move(const geometry::Pose4& X_TableFlange, const Eigen::Vector2d& p_FlangeSensor_m,
                                  const SensorMove& move, const SensorMoveClamps& clamps, double period_s) {
  if (!(period_s > 0) || !std::isfinite(period_s)) {
    throw std::invalid_argument(fmt::format("control period {} s: must be > 0", period_s));
  }
  // A constant twist moves the flange in a straight line while r turns uniformly: exactly the
  // path of move_linear to the discrete move's target, so one finite difference over the period
  // reproduces it.
  const geometry::Pose4 next = compose_sensor_move(X_TableFlange, p_FlangeSensor_m, move, clamps);
  return {(next.x_m - X_TableFlange.x_m) / period_s, (next.y_m - X_TableFlange.y_m) / period_s,
          (next.z_m - X_TableFlange.z_m) / period_s, (next.r_rad - X_TableFlange.r_rad) / period_s};
}

SensorMove sensor_move_between(const geometry::Pose4& X_TableFlange_from, const geometry::Pose4& X_TableFlange_to,
                               const Eigen::Vector2d& p_FlangeSensor_m) {
  const geometry::Pose2 X_TableSensor_from = sensor_pose(X_TableFlange_from, p_FlangeSensor_m);
  const geometry::Pose2 X_TableSensor_to = sensor_pose(X_TableFlange_to, p_FlangeSensor_m);
  const Eigen::Vector2d p = X_TableSensor_to.position() - X_TableSensor_from.position();
  const double c = std::cos(X_TableSensor_from.theta_rad), s = std::sin(X_TableSensor_from.theta_rad);
  SensorMove m;
  m.forward_m = c * p.x() + s * p.y();
  m.lateral_m = -s * p.x() + c * p.y();
  m.yaw_rad = X_TableFlange_to.r_rad - X_TableFlange_from.r_rad;
  return m;
}

}  // namespace c2f::control
