#pragma once
// What a skill may do with a robot, whatever the backend (simulation or a real MG400).
// Nothing here gives ground truth: a skill sees proprioception, camera and tactile images, and
// the clock, exactly as it would on the real cell.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <string>

#include "geometry/camera_model.hpp"
#include "geometry/pose.hpp"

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

/// The calibrated eye-in-hand camera: intrinsics and its pose on the flange. This is
/// calibration, known on a real robot too, not ground truth.
struct CameraCalibration {
  geometry::PinholeIntrinsics intrinsics;
  Eigen::Isometry3d X_FlangeCamera = Eigen::Isometry3d::Identity();
};

/// The tactile sensor's mounting and image convention, shared by every backend and estimator.
///
/// Sensor frame S: origin at the dome's centre, x_S along the end effector's heading r (out of
/// the dome toward the object), z_S up (table z), y_S = z_S x x_S (to the left). The dome is the
/// front half of a sphere of radius R about the origin; its tip is at (R, 0, 0).
///
/// Image: square, N x N (64 by default). Row 0 is z_S = +R, the last row z_S = -R; column 0 is
/// y_S = +R, the last column y_S = -R (the dome seen from behind, looking along +x_S). A pixel
/// holds the indentation delta(y, z) = max(0, sqrt(R^2 - y^2 - z^2) - x_surface(y, z)): how far
/// the object's surface reaches into the undeformed dome along -x_S at that point, as
/// round(255 * min(delta / depth_full_scale_m, 1)).
///
/// Contact pose read from it: contact depth = max delta (along x_S); surface angle alpha = the
/// rotation about z_S from x_S to the surface's inward normal (into the object). A face square
/// to the sensor has alpha = 0; its deepest point sits at y_S = R sin(alpha).
struct TactileCalibration {
  Eigen::Vector3d p_FlangeDomeCentre_m = Eigen::Vector3d::Zero();
  double dome_radius_m = 0.02;
  /// Depth in metres that the maximum tactile pixel value (255) stands for.
  double depth_full_scale_m = 0.005;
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
