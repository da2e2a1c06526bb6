#pragma once
// The initial push pose (paper §III.B, Fig. 2(c)): which face of the object's bounding rectangle
// to push, the sensor pose square to it, and a collision-free approach. Table frame, SI.
#include <Eigen/Core>
#include <vector>

#include "control/footprint.hpp"
#include "geometry/pose.hpp"

namespace c2f::control {

/// The direction from the object's centre to the target (rad, table frame). The paper's rule
/// (push the side facing away from the target along the axis where the distance to it is
/// larger) is, for a rectangle aligned with the table, the face most opposed to this direction;
/// choose_push_face on it keeps that rule and extends it to any orientation and face count (an
/// octagon at (270, 70) mm with the target at (380, 0) mm is pushed at -45 deg, not along x).
double initial_push_direction_rad(const Eigen::Vector2d& p_objectCentre, const Eigen::Vector2d& p_target);

/// One face of the object's footprint.
struct PushFace {
  /// Which of face_normals_rad (for a rectangle 0: +x of the object, 1: +y, 2: -x, 3: -y);
  /// -1 for a round footprint.
  int index = 0;
  /// The face's outward normal in the table frame (rad).
  double outward_normal_rad = 0;
  Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();
  /// Distance from the object's centre to the face (half the size across it), m.
  double half_extent_m = 0;
  /// Half the face's width (along the face), m.
  double half_width_m = 0;
};

/// The face to push so the object moves along `push_direction_rad`: the one whose outward
/// normal points most nearly against that direction (the side facing away from the target); on
/// a round footprint the point straight against it. `object`: centre and orientation.
/// Throws std::invalid_argument for an invalid footprint.
PushFace choose_push_face(const geometry::Pose2& object, const Footprint& footprint, double push_direction_rad);

struct PushPlanParams {
  /// Height of the dome's centre above the table while pushing, m.
  double sensor_height_m = 0.02;
  /// End-effector height for travelling above objects, m.
  double safe_height_m = 0.12;
  /// Gap between the dome's tip and the face before the final approach, m.
  double standoff_m = 0.01;
  /// Dome radius (robot::TactileCalibration::dome_radius_m), m.
  double dome_radius_m = 0.02;
  /// The dome centre in the flange frame (robot::TactileCalibration::p_FlangeDomeCentre_m).
  Eigen::Vector3d p_FlangeSensor_m = Eigen::Vector3d::Zero();
};

struct PushPlan {
  PushFace face;
  /// The sensor's heading (= end-effector r) while pushing: into the face.
  double heading_rad = 0;
  /// End effector with the dome's tip touching the face's centre.
  geometry::Pose4 contact_pose;
  /// End effector `standoff_m` short of contact at push height: where the descent ends.
  geometry::Pose4 pre_contact_pose;
  /// Rise at the current position, travel above the pre-contact point, descend to it. The skill
  /// then approaches along the heading toward `contact_pose` until the tactile depth passes its
  /// threshold.
  std::vector<geometry::Pose4> waypoints;
};

/// Plans the push of `object` along `push_direction_rad` from the arm's current pose.
/// `heading_rad` is chosen equal to the end effector's r modulo 2 pi so the wrist turns at most
/// half a turn, unless that would leave r's range [-pi, pi] (then the wrist turns the other way).
PushPlan plan_push(const geometry::Pose4& X_TableFlange_now, const geometry::Pose2& object, const Footprint& footprint,
                   double push_direction_rad, const PushPlanParams& params);

/// The push directions (rad) of the faces of `footprint` that advance the object toward
/// `p_target` (within 90 deg of the direction to it), most direct first; for a round footprint
/// the direct one, then 30 and 60 deg either side of it. The first is the paper's choice; the others are the fall-backs
/// when its push pose is out of the arm's reach.
std::vector<double> push_directions_toward(const geometry::Pose2& object, const Footprint& footprint,
                                           const Eigen::Vector2d& p_target);

}  // namespace c2f::control
