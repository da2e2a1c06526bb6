#pragma once
// The calibration of the cell's sensors: the eye-in-hand camera's intrinsics and mounting, and
// the tactile sensor's mounting and image convention. Known on a real robot too, not ground
// truth; every backend reports it (robot/robot.hpp) and the estimators read it.
#include <Eigen/Geometry>

#include "geometry/camera_model.hpp"

namespace c2f::robot {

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

}  // namespace c2f::robot
