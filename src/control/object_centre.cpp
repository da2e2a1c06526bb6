#include "control/object_centre.hpp"

#include <algorithm>
#include <cmath>

namespace c2f::control {

namespace {
Eigen::Vector2d inward_normal(const geometry::Pose2& X_TableSensor, double contact_angle_rad) {
  const double a = X_TableSensor.theta_rad + contact_angle_rad;
  return {std::cos(a), std::sin(a)};
}
Eigen::Vector2d left_tangent(const geometry::Pose2& X_TableSensor, double contact_angle_rad) {
  const double a = X_TableSensor.theta_rad + contact_angle_rad;
  return {-std::sin(a), std::cos(a)};
}
}  // namespace

Eigen::Vector2d estimate_contact_point(const geometry::Pose2& X_TableSensor, double dome_radius_m,
                                       double contact_depth_m, double contact_angle_rad) {
  const double face_distance_m = dome_radius_m - contact_depth_m * std::cos(contact_angle_rad);
  return X_TableSensor.position() + face_distance_m * inward_normal(X_TableSensor, contact_angle_rad);
}

Eigen::Vector2d estimate_object_centre(const geometry::Pose2& X_TableSensor, double dome_radius_m,
                                       double contact_depth_m, double contact_angle_rad, double half_extent_m,
                                       double contact_offset_m) {
  return estimate_contact_point(X_TableSensor, dome_radius_m, contact_depth_m, contact_angle_rad) +
         half_extent_m * inward_normal(X_TableSensor, contact_angle_rad) -
         contact_offset_m * left_tangent(X_TableSensor, contact_angle_rad);
}

double contact_offset_for_centre(const geometry::Pose2& X_TableSensor, double dome_radius_m, double contact_depth_m,
                                 double contact_angle_rad, double half_extent_m, const Eigen::Vector2d& p_centre) {
  const Eigen::Vector2d centred =
      estimate_object_centre(X_TableSensor, dome_radius_m, contact_depth_m, contact_angle_rad, half_extent_m, 0);
  return left_tangent(X_TableSensor, contact_angle_rad).dot(centred - p_centre);
}

double round_centre_distance_m(double dome_radius_m, double dome_height_m, double contact_depth_m,
                               double contact_angle_rad, const RoundObject& object) {
  const double depth_along_normal_m = contact_depth_m * std::cos(contact_angle_rad);
  if (!object.sphere) return dome_radius_m - depth_along_normal_m + object.radius_m;
  const double rise_m = object.radius_m - dome_height_m;  // sphere centre above the dome centre
  const double centres_m = dome_radius_m + object.radius_m;
  const double cos_elevation = std::sqrt(std::max(0.0, 1.0 - (rise_m / centres_m) * (rise_m / centres_m)));
  const double apart_m = centres_m - depth_along_normal_m * cos_elevation;
  return std::sqrt(std::max(0.0, apart_m * apart_m - rise_m * rise_m));
}

Eigen::Vector2d estimate_round_object_centre(const geometry::Pose2& X_TableSensor, double dome_radius_m,
                                             double dome_height_m, double contact_depth_m, double contact_angle_rad,
                                             const RoundObject& object) {
  return X_TableSensor.position() +
         round_centre_distance_m(dome_radius_m, dome_height_m, contact_depth_m, contact_angle_rad, object) *
             inward_normal(X_TableSensor, contact_angle_rad);
}

double contact_offset_after_turn_m(double offset_m, double centre_to_dome_m, double turn_rad) {
  // The dome centre at (-L, o) in the face's (normal, tangent) frame, seen from the turned frame.
  return offset_m * std::cos(turn_rad) + centre_to_dome_m * std::sin(turn_rad);
}

}  // namespace c2f::control
