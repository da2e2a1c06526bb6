#pragma once
// A pinhole camera model shared by the renderer (sim) and the vision pipeline (perception).
// Camera frame C follows OpenCV: x right, y down, z along the optical axis.
#include <Eigen/Geometry>
#include <optional>

namespace c2f::geometry {

struct PinholeIntrinsics {
  int width_px = 256;
  int height_px = 256;
  double fx_px = 0;
  double fy_px = 0;
  double cx_px = 0;
  double cy_px = 0;

  /// Square pixels, principal point at the image centre, `fov_rad` across the width.
  static PinholeIntrinsics from_fov(int width_px, int height_px, double fov_rad);
};

/// Projects a point in the camera frame to pixel coordinates; nullopt behind the camera.
std::optional<Eigen::Vector2d> project(const PinholeIntrinsics& K, const Eigen::Vector3d& p_C);

/// The point in the camera frame at pixel `uv` and depth `z_m` along the optical axis.
Eigen::Vector3d unproject(const PinholeIntrinsics& K, const Eigen::Vector2d& uv, double z_m);

/// The camera looking straight down (optical axis -z of the table), mounted on the end
/// effector. Its x axis points along the end effector's +x when r = 0, so image "right" is the
/// flange's x axis and image "down" is the flange's -y axis.
/// `X_FlangeCamera`: the camera's pose in the flange frame.
Eigen::Isometry3d downward_camera_mount(const Eigen::Vector3d& offset_m);

}  // namespace c2f::geometry
