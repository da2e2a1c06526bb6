#include "control/target_alignment.hpp"

#include <cmath>

#include "geometry/angles.hpp"
#include "geometry/units.hpp"

namespace c2f::control {

double bearing_to_point_rad(const geometry::Pose2& X_TableSensor,
                            const Eigen::Vector2d& p_Table_target) {
  const Eigen::Vector2d d = p_Table_target - X_TableSensor.position();
  return geometry::wrap_angle(std::atan2(d.y(), d.x()) - X_TableSensor.theta_rad);
}

double bearing_of_direction_rad(const geometry::Pose2& X_TableSensor, double direction_rad) {
  return geometry::wrap_angle(direction_rad - X_TableSensor.theta_rad);
}

double stage2_push_direction_rad(const Eigen::Vector2d& p_Table_objectCentre,
                                 const geometry::Pose2& target) {
  const Eigen::Vector2d normal{-std::sin(target.theta_rad), std::cos(target.theta_rad)};
  const double signed_distance = normal.dot(p_Table_objectCentre - target.position());
  const double half_turn = geometry::kPi / 2;
  return geometry::wrap_angle(signed_distance > 0 ? target.theta_rad - half_turn
                                                  : target.theta_rad + half_turn);
}

double TargetAlignment::update(double bearing_rad, double reference_bearing_rad, double dt_s) {
  return -pid_.update(geometry::wrap_angle(bearing_rad - reference_bearing_rad), dt_s);
}

}  // namespace c2f::control
