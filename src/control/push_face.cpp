#include "control/push_face.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "control/sensor_move.hpp"
#include "geometry/angles.hpp"
#include "geometry/units.hpp"

namespace c2f::control {

using geometry::kPi;

double initial_push_direction_rad(const Eigen::Vector2d& p_objectCentre, const Eigen::Vector2d& p_target) {
  const Eigen::Vector2d d = p_target - p_objectCentre;
  return std::atan2(d.y(), d.x());
}

PushFace choose_push_face(const geometry::Pose2& object, const Footprint& footprint, double push_direction_rad) {
  if (!is_valid(footprint)) {
    throw std::invalid_argument("choose_push_face: footprint sizes must be positive, faces 0 or >= 3");
  }
  PushFace best;
  if (footprint.faces == 0) {
    best.index = -1;
    best.outward_normal_rad = geometry::wrap_angle(push_direction_rad + kPi);
  } else {
    double best_score = -2;
    const std::vector<double> normals = face_normals_rad(footprint, object.theta_rad);
    for (int k = 0; k < static_cast<int>(normals.size()); ++k) {
      const double score = -std::cos(normals[k] - push_direction_rad);
      if (score > best_score + 1e-12) {
        best_score = score;
        best.index = k;
        best.outward_normal_rad = normals[k];
      }
    }
  }
  best.half_extent_m = centre_to_face_m(footprint, object.theta_rad, best.outward_normal_rad);
  best.half_width_m = face_half_width_m(footprint, object.theta_rad, best.outward_normal_rad);
  const Eigen::Vector2d normal{std::cos(best.outward_normal_rad), std::sin(best.outward_normal_rad)};
  best.centre_m = object.position() + best.half_extent_m * normal;
  return best;
}

PushPlan plan_push(const geometry::Pose4& X_TableFlange_now, const geometry::Pose2& object, const Footprint& footprint,
                   double push_direction_rad, const PushPlanParams& params) {
  PushPlan plan;
  plan.face = choose_push_face(object, footprint, push_direction_rad);
  // Into the face, expressed near the current wrist angle.
  const double into_face = plan.face.outward_normal_rad + kPi;
  plan.heading_rad = X_TableFlange_now.r_rad + geometry::wrap_angle(into_face - X_TableFlange_now.r_rad);
  // The wrist's r is limited to [-pi, pi]: past it, take the same heading the long way round.
  if (std::abs(plan.heading_rad) > kPi) plan.heading_rad = geometry::wrap_angle(plan.heading_rad);
  const Eigen::Vector2d heading{std::cos(plan.heading_rad), std::sin(plan.heading_rad)};
  const Eigen::Vector2d p_FS = params.p_FlangeSensor_m.head<2>();
  const double flange_z = params.sensor_height_m - params.p_FlangeSensor_m.z();

  auto flange_at = [&](double gap_m) {
    const Eigen::Vector2d dome = plan.face.centre_m - (params.dome_radius_m + gap_m) * heading;
    geometry::Pose4 pose = flange_for_sensor({dome.x(), dome.y(), plan.heading_rad}, p_FS, flange_z);
    pose.r_rad = plan.heading_rad;
    return pose;
  };
  plan.contact_pose = flange_at(0);
  plan.pre_contact_pose = flange_at(params.standoff_m);

  const double travel_z = std::max(params.safe_height_m, X_TableFlange_now.z_m);
  geometry::Pose4 rise = X_TableFlange_now;
  rise.z_m = travel_z;
  geometry::Pose4 travel = plan.pre_contact_pose;
  travel.z_m = travel_z;
  plan.waypoints = {rise, travel, plan.pre_contact_pose};
  return plan;
}

std::vector<double> push_directions_toward(const geometry::Pose2& object, const Footprint& footprint,
                                           const Eigen::Vector2d& p_target) {
  const double direct = initial_push_direction_rad(object.position(), p_target);
  if (footprint.faces == 0) {
    // Any point of a round outline is a face: straight at the target, then ever more obliquely
    // (stage 1 steers the rest of the way).
    std::vector<double> directions{direct};
    for (double off_deg : {30.0, 60.0}) {
      directions.push_back(geometry::wrap_angle(direct + geometry::deg_to_rad(off_deg)));
      directions.push_back(geometry::wrap_angle(direct - geometry::deg_to_rad(off_deg)));
    }
    return directions;
  }
  std::vector<double> directions;
  for (double normal : face_normals_rad(footprint, object.theta_rad)) {
    const double push = geometry::wrap_angle(normal + kPi);
    if (std::cos(push - direct) > 1e-9) directions.push_back(push);
  }
  std::stable_sort(directions.begin(), directions.end(),
                   [direct](double a, double b) { return std::cos(a - direct) > std::cos(b - direct); });
  return directions;
}

}  // namespace c2f::control
