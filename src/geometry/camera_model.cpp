#include "geometry/camera_model.hpp"

#include <cmath>

namespace c2f::geometry {

PinholeIntrinsics PinholeIntrinsics::from_fov(int width_px, int height_px, double fov_rad) {
  PinholeIntrinsics K;
  K.width_px = width_px;
  K.height_px = height_px;
  K.fx_px = (width_px / 2.0) / std::tan(fov_rad / 2.0);
  K.fy_px = K.fx_px;
  K.cx_px = width_px / 2.0;
  K.cy_px = height_px / 2.0;
  return K;
}

std::optional<Eigen::Vector2d> project(const PinholeIntrinsics& K, const Eigen::Vector3d& p_C) {
  if (p_C.z() <= 1e-9) return std::nullopt;
  return Eigen::Vector2d{K.fx_px * p_C.x() / p_C.z() + K.cx_px, K.fy_px * p_C.y() / p_C.z() + K.cy_px};
}

Eigen::Vector3d unproject(const PinholeIntrinsics& K, const Eigen::Vector2d& uv, double z_m) {
  return {(uv.x() - K.cx_px) / K.fx_px * z_m, (uv.y() - K.cy_px) / K.fy_px * z_m, z_m};
}

Eigen::Isometry3d downward_camera_mount(const Eigen::Vector3d& offset_m) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translate(offset_m);
  // Camera x = flange x, camera y = flange -y, camera z = flange -z (looking down).
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  X.linear() = R;
  return X;
}

}  // namespace c2f::geometry
