#include "control/sensor_move.hpp"

#include <algorithm>

namespace c2f::control {

SensorMove clamp_move(const SensorMove& m, const SensorMoveClamps& c) {
  return {std::clamp(m.forward_m, -c.forward_m, c.forward_m), std::clamp(m.normal_m, -c.normal_m, c.normal_m),
          std::clamp(m.lateral_m, -c.lateral_m, c.lateral_m), std::clamp(m.yaw_rad, -c.yaw_rad, c.yaw_rad)};
}

geometry::Pose2 sensor_pose(const geometry::Pose4& X_TableFlange, const Eigen::Vector2d& p_FlangeSensor_m) {
  return geometry::compose(X_TableFlange.planar(), {p_FlangeSensor_m.x(), p_FlangeSensor_m.y(), 0});
}

geometry::Pose4 flange_for_sensor(const geometry::Pose2& X_TableSensor, const Eigen::Vector2d& p_FlangeSensor_m,
                                  double z_m) {
  const geometry::Pose2 X_SensorFlange = geometry::inverse({p_FlangeSensor_m.x(), p_FlangeSensor_m.y(), 0});
  const geometry::Pose2 X_TableFlange = geometry::compose(X_TableSensor, X_SensorFlange);
  return {X_TableFlange.x_m, X_TableFlange.y_m, z_m, X_TableFlange.theta_rad};
}

geometry::Pose4 compose_sensor_move(const geometry::Pose4& X_TableFlange, const Eigen::Vector2d& p_FlangeSensor_m,
                                    const SensorMove& move, const SensorMoveClamps& clamps) {
  const SensorMove m = clamp_move(move, clamps);
  const geometry::Pose2 X_TableSensor = sensor_pose(X_TableFlange, p_FlangeSensor_m);
  const geometry::Pose2 X_TableSensorNext =
      geometry::compose(X_TableSensor, {m.forward_m + m.normal_m, m.lateral_m, m.yaw_rad});
  geometry::Pose4 next = flange_for_sensor(X_TableSensorNext, p_FlangeSensor_m, X_TableFlange.z_m);
  next.r_rad = X_TableFlange.r_rad + m.yaw_rad;  // continuous r: no wrap-around swings of the wrist
  return next;
}

}  // namespace c2f::control
