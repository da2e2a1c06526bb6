#pragma once
// Planar and end-effector poses. Frames are named in variables as X_AB (pose of B in A),
// following Drake: the table frame T has z up with its origin at the table surface, the robot
// base frame coincides with it in x and y.
#include <Eigen/Geometry>

namespace c2f::geometry {

/// A planar pose in the table frame: position (metres) and yaw (radians).
struct Pose2 {
  double x_m = 0;
  double y_m = 0;
  double theta_rad = 0;

  Eigen::Vector2d position() const { return {x_m, y_m}; }
  bool operator==(const Pose2&) const = default;
};

/// The pose of a 4-DoF arm's end effector (MG400: x, y, z and rotation r about z), SI units.
struct Pose4 {
  double x_m = 0;
  double y_m = 0;
  double z_m = 0;
  double r_rad = 0;

  Eigen::Vector3d position() const { return {x_m, y_m, z_m}; }
  Pose2 planar() const { return {x_m, y_m, r_rad}; }
  bool operator==(const Pose4&) const = default;
};

/// Composes planar poses: X_AC = X_AB * X_BC.
Pose2 compose(const Pose2& X_AB, const Pose2& X_BC);
/// The inverse X_BA of X_AB.
Pose2 inverse(const Pose2& X_AB);
/// A point p_B expressed in frame A.
Eigen::Vector2d transform(const Pose2& X_AB, const Eigen::Vector2d& p_B);

/// The rigid transform of a 4-DoF pose (rotation about z only).
Eigen::Isometry3d to_isometry(const Pose4& pose);

}  // namespace c2f::geometry
