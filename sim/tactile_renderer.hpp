#pragma once
// The tactile image of robot.hpp's TactileCalibration convention: an N x N 8-bit depth map of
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

/// The indentation delta(y, z) in metres (CV_64FC1, N x N), no noise.
cv::Mat tactile_depth_map(const CellSnapshot& cell, const Eigen::Isometry3d& X_TableSensor,
                          const TactileRenderOptions& options);

/// The 8-bit image: round(255 * min(delta / full_scale, 1)), with noise drawn from `rng`.
cv::Mat render_tactile(const CellSnapshot& cell, const Eigen::Isometry3d& X_TableSensor,
                       const TactileRenderOptions& options, std::mt19937_64& rng);

}  // namespace c2f::sim
