#pragma once
// The tactile image of robot/calibration.hpp's TactileCalibration convention: an N x N 8-bit depth map of
// how far object surfaces reach into the undeformed dome along -x_S, computed by casting one ray
// per pixel along +x_S from behind the dome and intersecting the object solids exactly.
#include <opencv2/core.hpp>
#include <random>

#include "sim/cell_snapshot.hpp"

namespace c2f::sim {

struct TactileRenderOptions {
  int resolution_px = 64;
  double dome_radius_m = 0.02;
  double depth_full_scale_m = 0.005;
  /// Gaussian noise on the indentation where it is > 0 (metres); 0 for none.
  double noise_sigma_m = 0.0;
};

/// The indentation delta(y, z) in metres (CV_64FC1, N x N), no noise. With `shift_yz_m` each
/// pixel shows the indentation at its centre minus the shift (the map moved by the shift along
/// y_S, z_S: the membrane's shear), sampled exactly.
cv::Mat tactile_depth_map(const CellSnapshot& cell, const Eigen::Isometry3d& X_TableSensor,
                          const TactileRenderOptions& options,
                          const Eigen::Vector2d& shift_yz_m = Eigen::Vector2d::Zero());

/// The 8-bit image of a depth map: round(255 * min(delta / full_scale, 1)), with the options'
/// contact noise (where delta > 0) drawn from `rng`.
cv::Mat tactile_image_from_depth(const cv::Mat& depth_m, const TactileRenderOptions& options, std::mt19937_64& rng);

/// The membrane's errors (realism.hpp), made in the depth map rather than in an estimate.
struct MembraneErrors {
  double noise_sigma_m = 0;  ///< Gaussian noise on every pixel of the dome's disc
  double blur_sigma_px = 0;  ///< Gaussian blur of the indentation
  double gain = 1;           ///< depth scale error of the sensor
  double hysteresis = 0;     ///< fraction of the previous image's indentation that persists
};

/// The depth map as the sensor reports it: shifted by the shear `shear_yz_m` (the membrane's
/// tangential displacement along y_S, z_S), max'd with `hysteresis` x `previous_m` (same size,
/// or empty), blurred, scaled by the gain, noise added on the disc of radius `dome_radius_m`,
/// clamped to >= 0. `previous_m` receives the result before the noise (for the next image).
cv::Mat apply_membrane_errors(const cv::Mat& depth_m, const MembraneErrors& errors, const Eigen::Vector2d& shear_yz_m,
                              double dome_radius_m, cv::Mat& previous_m, std::mt19937_64& rng);

/// The 8-bit image: round(255 * min(delta / full_scale, 1)), with noise drawn from `rng`.
cv::Mat render_tactile(const CellSnapshot& cell, const Eigen::Isometry3d& X_TableSensor,
                       const TactileRenderOptions& options, std::mt19937_64& rng);

}  // namespace c2f::sim
