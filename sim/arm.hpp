#pragma once
// An MG400-like 4-DoF end effector (x, y, z, r), kinematic: position moves follow trapezoidal
// profiles in simulation time; a velocity mode holds a twist. Table frame T = robot base in x, y.
#include <string>

#include "geometry/pose.hpp"
#include "robot/robot.hpp"
#include "sim/scene.hpp"

namespace c2f::sim {

/// The reachable set of the flange (MG400-like; the table frame's origin is the base axis).
struct Workspace {
  double radius_min_m = 0.17;  ///< horizontal distance from the base axis
  double radius_max_m = 0.44;
  double z_min_m = 0.065;  ///< flange height above the table (keeps the dome off the table)
  double z_max_m = 0.35;
  double r_min_rad = -3.14159265358979323846;
  double r_max_rad = 3.14159265358979323846;

  /// Empty if `p` is inside; otherwise the reason, naming the limit in mm / degrees.
  std::string check(const geometry::Pose4& p) const;
  /// Empty if the whole straight segment a -> b stays inside.
  std::string check_segment(const geometry::Pose4& a, const geometry::Pose4& b) const;
};

/// A 1-D trapezoidal (or triangular) profile over `distance` from rest to rest.
struct Trapezoid {
  double distance = 0, v_max = 1, a_max = 1;
  double t_accel = 0, t_cruise = 0, v_peak = 0;

  static Trapezoid plan(double distance, double v_max, double a_max);
  double duration() const { return 2 * t_accel + t_cruise; }
  double position(double t) const;
  double velocity(double t) const;
};

class Arm {
 public:
  Arm(const ArmSpec& spec, const geometry::Pose4& start, Workspace workspace = {});

  /// Starts a straight move from the current pose (from rest) at up to `speed_m_s` (clamped to
  /// the arm's limit). Refused, with the limit named, if the target or the path leaves the
  /// workspace or the speed is not positive.
  robot::CommandResult move_linear(const geometry::Pose4& target, double speed_m_s, double now_s);
  /// Holds a twist (m/s, rad/s; clamped to the limits), reached within the accel limits. The
  /// arm stops at the workspace boundary and records the reason in last_fault().
  robot::CommandResult move_velocity(const robot::Twist4& twist, double now_s);
  /// Decelerates to rest within the acceleration limits.
  void stop(double now_s);
  /// Advances the arm's state to time `t_s` (monotonic).
  void update(double t_s);
  /// Teleports (tests and harness set-up), refused outside the workspace.
  robot::CommandResult reset(const geometry::Pose4& pose, double now_s);

  const geometry::Pose4& pose() const { return pose_; }
  bool is_moving() const { return mode_ != Mode::kIdle; }
  /// Time the current linear move ends (its profile's duration after its start).
  double move_end_time_s() const { return t0_ + profile_.duration(); }
  const std::string& last_fault() const { return fault_; }
  const Workspace& workspace() const { return workspace_; }
  const ArmSpec& spec() const { return spec_; }

 private:
  enum class Mode { kIdle, kLinear, kVelocity, kStopping };
  struct Vel4 {
    double x = 0, y = 0, z = 0, r = 0;
  };
  Vel4 current_velocity(double t) const;
  geometry::Pose4 linear_pose(double t) const;

  ArmSpec spec_;
  Workspace workspace_;
  Mode mode_ = Mode::kIdle;
  geometry::Pose4 pose_;
  double t_ = 0;
  // Linear / stopping segment.
  double t0_ = 0;
  geometry::Pose4 start_, target_;
  Trapezoid profile_;
  Vel4 stop_v0_;
  double stop_duration_ = 0;
  // Velocity mode.
  Vel4 twist_target_, twist_;
  std::string fault_;
};

}  // namespace c2f::sim
