#include "control/termination.hpp"

#include <cmath>
#include <limits>

namespace c2f::control {

bool stage1_done(const Eigen::Vector2d& p_objectCentre, const Eigen::Vector2d& p_target, double radius_m) {
  return (p_objectCentre - p_target).norm() <= radius_m;
}

bool stage1_passing_target(double distance_m, double closest_distance_m, double margin_m) {
  return distance_m > closest_distance_m + margin_m;
}

double signed_distance_to_target_line(const Eigen::Vector2d& p, const geometry::Pose2& target) {
  const Eigen::Vector2d normal{-std::sin(target.theta_rad), std::cos(target.theta_rad)};
  return normal.dot(p - target.position());
}

double remaining_to_target_line(const Eigen::Vector2d& p_objectCentre, const geometry::Pose2& target,
                                double push_direction_rad) {
  // The signed distance falls by sin(push - theta) per metre pushed.
  const double closing = std::sin(push_direction_rad - target.theta_rad);
  if (std::abs(closing) < 1e-6) return std::numeric_limits<double>::infinity();
  return -signed_distance_to_target_line(p_objectCentre, target) / closing;
}

bool stage2_done(const Eigen::Vector2d& p_objectCentre, const geometry::Pose2& target, double push_direction_rad,
                 double tolerance_m) {
  return remaining_to_target_line(p_objectCentre, target, push_direction_rad) <= tolerance_m;
}

double remaining_along_push_line(const Eigen::Vector2d& p_objectCentre, const Eigen::Vector2d& p_target,
                                 double push_direction_rad) {
  const Eigen::Vector2d direction{std::cos(push_direction_rad), std::sin(push_direction_rad)};
  return direction.dot(p_target - p_objectCentre);
}

bool stage3_done(const Eigen::Vector2d& p_objectCentre, const Eigen::Vector2d& p_target, double push_direction_rad,
                 double tolerance_m) {
  return remaining_along_push_line(p_objectCentre, p_target, push_direction_rad) <= tolerance_m;
}

bool single_stage_done(const Eigen::Vector2d& p_objectCentre, const Eigen::Vector2d& p_target, double tolerance_m) {
  return (p_objectCentre - p_target).norm() <= tolerance_m;
}

}  // namespace c2f::control
