#pragma once
// The eye-in-hand camera image: the table, objects and walls seen by a pinhole camera looking
// down, by projecting convex faces and filling them (painter's order), Lambert shading, seeded
// lighting variation and pixel noise. The end effector itself is not drawn (it is outside the
// camera's view on the real mount).
#include <opencv2/core.hpp>
#include <random>

#include "geometry/camera_model.hpp"
#include "sim/cell_snapshot.hpp"

namespace c2f::sim {

struct CameraRenderOptions {
  double noise_sigma = 2.0;         ///< grey levels, Gaussian per pixel and channel
  double lighting_variation = 0.08; ///< relative gain and light-direction jitter per image
};

/// Renders the BGR image of camera pose `X_TableCamera` (OpenCV camera frame: z along the
/// optical axis). Draws from `rng` for lighting and noise (nothing when both are 0).
cv::Mat render_camera(const CellSnapshot& cell, const geometry::PinholeIntrinsics& K,
                      const Eigen::Isometry3d& X_TableCamera, const CameraRenderOptions& options,
                      std::mt19937_64& rng);

}  // namespace c2f::sim
