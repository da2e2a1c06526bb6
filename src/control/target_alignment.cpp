#include "control/target_alignment.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/angles.hpp"
#include "geometry/units.hpp"

namespace c2f::control {

double bearing_to_point_rad(const geometry::Pose2& X_TableSensor, const Eigen::Vector2d& p_Table_target) {
  const Eigen::Vector2d d = p_Table_target - X_TableSensor.position();
  return geometry::wrap_angle(std::atan2(d.y(), d.x()) - X_TableSensor.theta_rad);
}

double bearing_of_direction_rad(const geometry::Pose2& X_TableSensor, double direction_rad) {
  return geometry::wrap_angle(direction_rad - X_TableSensor.theta_rad);
}

double bearing_within_turn_rad(double heading_rad, double bearing_rad, double first_heading_rad, double max_turn_rad) {
  const double wanted = geometry::wrap_angle(heading_rad + bearing_rad - first_heading_rad);
  const double allowed = std::clamp(wanted, -max_turn_rad, max_turn_rad);
  return geometry::wrap_angle(first_heading_rad + allowed - heading_rad);
}

double line_pursuit_bearing_rad(const geometry::Pose2& X_TableSensor, const Eigen::Vector2d& p_Table_objectCentre,
                                const Eigen::Vector2d& p_Table_target, double direction_rad, double lookahead_m) {
  const Eigen::Vector2d u{std::cos(direction_rad), std::sin(direction_rad)};
  const Eigen::Vector2d foot = p_Table_target + u.dot(p_Table_objectCentre - p_Table_target) * u;
  const Eigen::Vector2d d = foot + lookahead_m * u - p_Table_objectCentre;
  return geometry::wrap_angle(std::atan2(d.y(), d.x()) - X_TableSensor.theta_rad);
}

double stage3_lookahead_m(double lookahead_m, double remaining_m) {
  constexpr double kHoldStretch_m = 0.03, kHoldFactor = 3.0;
  const double hold = std::clamp(1.0 - remaining_m / kHoldStretch_m, 0.0, 1.0);
  return lookahead_m * (1.0 + (kHoldFactor - 1.0) * hold);
}

std::vector<double> stage2_push_directions_rad(const Eigen::Vector2d& p_Table_objectCentre,
                                               const geometry::Pose2& target, int faces) {
  const int n = faces >= 3 ? faces : 4;
  const Eigen::Vector2d along{std::cos(target.theta_rad), std::sin(target.theta_rad)};
  const Eigen::Vector2d normal{-std::sin(target.theta_rad), std::cos(target.theta_rad)};
  const Eigen::Vector2d to_target = target.position() - p_Table_objectCentre;
  const double toward_line = normal.dot(to_target) >= 0 ? 1.0 : -1.0;
  const double toward_target = along.dot(to_target) >= 0 ? 1.0 : -1.0;
  struct Candidate {
    double direction, directness, progress;
  };
  std::vector<Candidate> candidates;
  for (int k = 0; k < n; ++k) {
    // Pushing the face whose outward normal is -d (at the target orientation) moves along d.
    const double d = geometry::wrap_angle(target.theta_rad + geometry::kPi + 2 * geometry::kPi * k / n);
    const Eigen::Vector2d u{std::cos(d), std::sin(d)};
    const double directness = toward_line * normal.dot(u);
    if (directness > 1e-9) candidates.push_back({d, directness, toward_target * along.dot(u)});
  }
  std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    if (std::abs(a.directness - b.directness) > 1e-9) return a.directness > b.directness;
    return a.progress > b.progress;
  });
  std::vector<double> directions;
  for (const Candidate& c : candidates) directions.push_back(c.direction);
  return directions;
}

double stage2_push_direction_rad(const Eigen::Vector2d& p_Table_objectCentre, const geometry::Pose2& target,
                                 int faces) {
  return stage2_push_directions_rad(p_Table_objectCentre, target, faces).front();
}

double lateral_move_to_offset_m(double desired_offset_m, double offset_m, double max_offset_m) {
  return std::clamp(desired_offset_m, -max_offset_m, max_offset_m) - offset_m;
}

double TargetAlignment::update(double bearing_rad, double reference_bearing_rad, double dt_s) {
  return -pid_.update(geometry::wrap_angle(bearing_rad - reference_bearing_rad), dt_s);
}

}  // namespace c2f::control
