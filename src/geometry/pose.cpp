#include "geometry/pose.hpp"

#include <cmath>

#include "geometry/angles.hpp"

namespace c2f::geometry {

Eigen::Vector2d transform(const Pose2& X_AB, const Eigen::Vector2d& p_B) {
  const double c = std::cos(X_AB.theta_rad);
  const double s = std::sin(X_AB.theta_rad);
  return {X_AB.x_m + c * p_B.x() - s * p_B.y(), X_AB.y_m + s * p_B.x() + c * p_B.y()};
}

Pose2 compose(const Pose2& X_AB, const Pose2& X_BC) {
  const Eigen::Vector2d p = transform(X_AB, X_BC.position());
  return {p.x(), p.y(), wrap_angle(X_AB.theta_rad + X_BC.theta_rad)};
}

Pose2 inverse(const Pose2& X_AB) {
  const double c = std::cos(X_AB.theta_rad);
  const double s = std::sin(X_AB.theta_rad);
  return {-(c * X_AB.x_m + s * X_AB.y_m), -(-s * X_AB.x_m + c * X_AB.y_m), wrap_angle(-X_AB.theta_rad)};
}

Eigen::Isometry3d to_isometry(const Pose4& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translate(pose.position());
  X.rotate(Eigen::AngleAxisd(pose.r_rad, Eigen::Vector3d::UnitZ()));
  return X;
}

}  // namespace c2f::geometry
