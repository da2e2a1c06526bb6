#pragma once
// Target alignment (Lloyd & Lepora): slide the sensor along the object's face so that the push
// turns toward the target. Bearings are angles about table z measured from the sensor's heading
// x_S, in (-pi, pi]; positive = the target is to the left.
#include <Eigen/Core>
#include <vector>

#include "control/pid.hpp"
#include "geometry/pose.hpp"

namespace c2f::control {

/// Bearing of the point `p_Table_target` seen from the sensor at `X_TableSensor` (planar).
/// Stage 1 and the single-stage pusher drive this to a reference of 0 (push toward the target).
double bearing_to_point_rad(const geometry::Pose2& X_TableSensor, const Eigen::Vector2d& p_Table_target);

/// Bearing of a fixed table-frame direction `direction_rad` seen from the sensor. Stage 2 pushes
/// in a fixed direction: drive this bearing to 0, which is the paper's fixed reference bearing.
double bearing_of_direction_rad(const geometry::Pose2& X_TableSensor, double direction_rad);

/// `bearing_rad` (measured from the sensor heading `heading_rad`) limited so that the heading it
/// asks for stays within ±`max_turn_rad` of `first_heading_rad` (table frame). Stage 1 uses it on
/// polygonal objects: the push direction is the pushed face's normal, so letting stage 1 turn the
/// push toward the target turns the object with it, and a rectangle turned 40 deg is left nearly
/// 45 deg off every face that stage 2 can push square to the target line.
double bearing_within_turn_rad(double heading_rad, double bearing_rad, double first_heading_rad, double max_turn_rad);

/// Stage 3's bearing (pure pursuit of the target line): of the point on the line through
/// `p_Table_target` along `direction_rad` that lies `lookahead_m` ahead of the object centre's
/// foot on the line, seen from the object centre (the push turns the object about its centre,
/// not about the sensor) and measured from the sensor heading. A shorter lookahead takes out a
/// sideways error sooner at the cost of turning the object more on the way. Precondition:
/// lookahead_m > 0.
double line_pursuit_bearing_rad(const geometry::Pose2& X_TableSensor, const Eigen::Vector2d& p_Table_objectCentre,
                                const Eigen::Vector2d& p_Table_target, double direction_rad, double lookahead_m);

/// Stage 3's lookahead (m) with `remaining_m` still to go to the target: `lookahead_m`, growing
/// to three times that over the last 30 mm. The object's heading at the end is its orientation
/// error, and pure pursuit at a fixed lookahead L ends still turning toward the line by about
/// (sideways error) / L; the longer lookahead makes the push end holding the line's direction.
double stage3_lookahead_m(double lookahead_m, double remaining_m);

/// Stage 2's push direction (table frame, rad): toward the line through the target along
/// `target.theta_rad`, square to one of the object's faces as they lie at the target
/// orientation, so that once the tactile servo has the pushed face flat on the sensor the object
/// has the target orientation. For a rectangle (faces 4) and any footprint whose faces include
/// the line's normal this is orthogonal to the target orientation (the paper's Fig. 5); a
/// hexagon is pushed along the face normal 30 deg off it. Of two equally direct directions the
/// one that also advances toward the target along the line wins. `faces`: as control::Footprint
/// (0, round: treated as 4). When the centre is on the line, pushes toward +normal.
double stage2_push_direction_rad(const Eigen::Vector2d& p_Table_objectCentre, const geometry::Pose2& target, int faces);

/// Every push direction that closes on the line square to a face at the target orientation,
/// best first (stage2_push_direction_rad is the first): the fall-backs when a push pose is out
/// of the arm's reach. Never empty (a footprint always has a face whose push closes on the line).
std::vector<double> stage2_push_directions_rad(const Eigen::Vector2d& p_Table_objectCentre,
                                               const geometry::Pose2& target, int faces);

/// PID on the bearing error (bearing - reference, wrapped) → the contact offset along the face
/// to hold (m, along y_S). Pushing to the right of an object's centre turns it left (and the
/// servoed sensor with it), so a target to the left (positive error) asks for a contact to the
/// right (negative y_S) for positive gains. Commanding the offset rather than a sideways velocity
/// matters: the turn rate follows the offset, so a velocity command integrates twice and the
/// pusher orbits the object instead of settling on the target (measured: an octagon circled
/// 180 deg past its stage-1 target).
class TargetAlignment {
 public:
  TargetAlignment() : TargetAlignment(PidGains{.kp = 0.01, .ki = 0, .kd = 0, .error_clamp = 1.0}) {}
  explicit TargetAlignment(const PidGains& gains) : pid_(gains) {}

  double update(double bearing_rad, double reference_bearing_rad, double dt_s);
  void reset() { pid_.reset(); }
  const PidGains& gains() const { return pid_.gains(); }

 private:
  Pid pid_;
};

/// The sideways move (m, along y_S) that takes the contact from `offset_m` to `desired_offset_m`,
/// the desired offset first limited to ±`max_offset_m` (keep the contact on the face).
double lateral_move_to_offset_m(double desired_offset_m, double offset_m, double max_offset_m);

}  // namespace c2f::control
