#pragma once
// Target alignment (Lloyd & Lepora): slide the sensor along the object's face so that the push
// turns toward the target. Bearings are angles about table z measured from the sensor's heading
// x_S, in (-pi, pi]; positive = the target is to the left.
#include <Eigen/Core>

#include "control/pid.hpp"
#include "geometry/pose.hpp"

namespace c2f::control {

/// Bearing of the point `p_Table_target` seen from the sensor at `X_TableSensor` (planar).
/// Stage 1 and the single-stage pusher drive this to a reference of 0 (push toward the target).
double bearing_to_point_rad(const geometry::Pose2& X_TableSensor,
                            const Eigen::Vector2d& p_Table_target);

/// Bearing of a fixed table-frame direction `direction_rad` seen from the sensor. Stage 2 pushes
/// in a fixed direction: drive this bearing to 0, which is the paper's fixed reference bearing.
double bearing_of_direction_rad(const geometry::Pose2& X_TableSensor, double direction_rad);

/// Stage 2's push direction (table frame, rad): orthogonal to the target orientation, from the
/// object's centre toward the line through the target along `target.theta_rad`.
/// When the centre is on the line, returns target.theta_rad + pi/2.
double stage2_push_direction_rad(const Eigen::Vector2d& p_Table_objectCentre,
                                 const geometry::Pose2& target);

/// PID on the bearing error (bearing - reference, wrapped) → lateral move along y_S (m).
/// Pushing to the right of an object's centre turns it left (and the servoed sensor with it),
/// so a target to the left (positive error) yields a move to the right (negative y_S) for
/// positive gains.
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

}  // namespace c2f::control
