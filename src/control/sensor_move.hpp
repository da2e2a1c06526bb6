#pragma once
// One discrete pushing move (Lloyd & Lepora, paper Fig. 3), composed in the sensor frame S and
// turned into an end-effector target in the table frame.
#include <Eigen/Core>
#include <limits>

#include "geometry/pose.hpp"

namespace c2f::control {

/// A move in the current sensor frame S: translation along x_S (forward step + normal
/// correction) and y_S (lateral), then a rotation about z_S through the dome's centre.
struct SensorMove {
  double forward_m = 0;
  double normal_m = 0;
  double lateral_m = 0;
  double yaw_rad = 0;
};

/// Symmetric per-component limits (absolute values).
struct SensorMoveClamps {
  double forward_m = std::numeric_limits<double>::infinity();
  double normal_m = std::numeric_limits<double>::infinity();
  double lateral_m = std::numeric_limits<double>::infinity();
  double yaw_rad = std::numeric_limits<double>::infinity();
};

/// Each component clamped to [-limit, limit].
SensorMove clamp_move(const SensorMove& move, const SensorMoveClamps& clamps);

/// The sensor frame in the table frame for an end effector at `X_TableFlange` whose dome centre
/// sits at `p_FlangeSensor_m` (x, y in the flange frame; S is not rotated against the flange).
geometry::Pose2 sensor_pose(const geometry::Pose4& X_TableFlange, const Eigen::Vector2d& p_FlangeSensor_m);

/// The end-effector target after applying `move` (clamped by `clamps`) to the sensor of the arm
/// at `X_TableFlange`. Height z is kept; r changes by exactly the yaw (never wrapped).
geometry::Pose4 compose_sensor_move(const geometry::Pose4& X_TableFlange, const Eigen::Vector2d& p_FlangeSensor_m,
                                    const SensorMove& move, const SensorMoveClamps& clamps);

/// The end-effector pose that puts the sensor frame at `X_TableSensor`, at height `z_m`.
geometry::Pose4 flange_for_sensor(const geometry::Pose2& X_TableSensor, const Eigen::Vector2d& p_FlangeSensor_m,
                                  double z_m);

}  // namespace c2f::control
