#pragma once
// What a skill may do with a robot, whatever the backend (simulation or a real MG400).
// Nothing here gives ground truth: a skill sees proprioception, camera and tactile images, and
// the clock, exactly as it would on the real cell.
#include <opencv2/core.hpp>
#include <string>

#include "geometry/pose.hpp"
#include "robot/calibration.hpp"

namespace c2f::robot {

/// The answer to a motion command: accepted, or refused with a reason naming the limit
/// ("x = 512 mm is outside the workspace (x <= 400 mm)").
struct CommandResult {
  bool accepted = true;
  std::string reason;

  static CommandResult ok() { return {}; }
  static CommandResult refused(std::string why) { return {false, std::move(why)}; }
  explicit operator bool() const { return accepted; }
};

/// A velocity command for the continuous mode, in the table frame: m/s and rad/s.
struct Twist4 {
  double vx_m_s = 0;
  double vy_m_s = 0;
  double vz_m_s = 0;
  double wr_rad_s = 0;
};

/// A robot arm carrying an eye-in-hand camera and a tactile sensor.
/// Poses are the flange (end-effector) pose in the robot base frame, SI units.
class Robot {
 public:
  virtual ~Robot() = default;

  /// Starts a straight-line move of the end effector to `target` at `speed_m_s` (the profile's
  /// cruise speed). Non-blocking: poll is_moving(). Refused moves leave the arm where it is.
  virtual CommandResult move_linear(const geometry::Pose4& target, double speed_m_s) = 0;
  /// Continuous velocity mode: holds this twist until the next command or stop().
  virtual CommandResult move_velocity(const Twist4& twist) = 0;
  /// Stops any motion (decelerating within the arm's limits).
  virtual void stop() = 0;
  /// True while a commanded motion has not finished.
  virtual bool is_moving() const = 0;
  /// Proprioception: the current end-effector pose.
  virtual geometry::Pose4 end_effector_pose() const = 0;

  /// A BGR 8-bit image from the eye-in-hand camera at the current pose.
  virtual cv::Mat camera_image() = 0;
  virtual CameraCalibration camera_calibration() const = 0;
  /// An 8-bit single-channel tactile image (Tactile Gym convention: brighter = deeper).
  virtual cv::Mat tactile_image() = 0;
  virtual TactileCalibration tactile_calibration() const = 0;

  /// The backend's clock in seconds: simulation time in sim, wall time on the real arm.
  virtual double now_s() const = 0;
  /// A fault that must halt the task (connection lost, alarm), or empty.
  virtual std::string fault() const { return {}; }
};

}  // namespace c2f::robot
