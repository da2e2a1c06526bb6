#include "sim/tactile_renderer.hpp"

#include <cmath>

#include "sim/shape_mesh.hpp"

namespace c2f::sim {

namespace {

struct Solid {
  const ObjectSpec* spec;
  ObjectSpec owned;
  Eigen::Isometry3d X_OS;  // sensor frame in the solid's frame
};

}  // namespace

cv::Mat tactile_depth_map(const CellSnapshot& cell, const Eigen::Isometry3d& X_TS, const TactileRenderOptions& opt) {
  const int N = opt.resolution_px;
  const double R = opt.dome_radius_m;
  cv::Mat depth(N, N, CV_64FC1, cv::Scalar(0));
  // Only solids whose bounding sphere reaches the dome can touch it.
  std::vector<Solid> solids;
  const Eigen::Vector3d p_TS = X_TS.translation();
  auto consider = [&](const ObjectSpec& spec, const Eigen::Isometry3d& X_TO, bool own) {
    const double half_h = spec.height_m / 2;
    const Eigen::Vector3d centre = X_TO * Eigen::Vector3d(0, 0, half_h);
    const double bound = std::hypot(spec.bounding_radius_m(), half_h);
    if ((centre - p_TS).norm() > bound + R) return;
    Solid s{own ? nullptr : &spec, own ? spec : ObjectSpec{}, X_TO.inverse() * X_TS};
    solids.push_back(std::move(s));
  };
  for (const ObjectState& o : cell.objects) consider(o.spec, o.X_TableObject, false);
  for (const Wall& w : cell.walls) {
    Eigen::Isometry3d X_TW = Eigen::Isometry3d::Identity();
    X_TW.translate(Eigen::Vector3d(w.pose.x_m, w.pose.y_m, 0));
    X_TW.rotate(Eigen::AngleAxisd(w.pose.theta_rad, Eigen::Vector3d::UnitZ()));
    consider(wall_spec(w), X_TW, true);
  }
  if (solids.empty()) return depth;
  const double pitch = 2 * R / N;
  for (int row = 0; row < N; ++row) {
    const double z = R - (row + 0.5) * pitch;
    for (int col = 0; col < N; ++col) {
      const double y = R - (col + 0.5) * pitch;
      const double r2 = R * R - y * y - z * z;
      if (r2 <= 0) continue;
      const double x_dome = std::sqrt(r2);
      // Ray from the back of the dome (x = -R) along +x_S.
      double x_surface = x_dome;
      for (const Solid& s : solids) {
        const ObjectSpec& spec = s.spec ? *s.spec : s.owned;
        const Eigen::Vector3d o = s.X_OS * Eigen::Vector3d(-R, y, z);
        const Eigen::Vector3d d = s.X_OS.linear().col(0);
        if (auto t = ray_entry(spec, o, d)) x_surface = std::min(x_surface, -R + *t);
      }
      depth.at<double>(row, col) = x_dome - x_surface;
    }
  }
  return depth;
}

cv::Mat render_tactile(const CellSnapshot& cell, const Eigen::Isometry3d& X_TS, const TactileRenderOptions& opt,
                       std::mt19937_64& rng) {
  const cv::Mat depth = tactile_depth_map(cell, X_TS, opt);
  cv::Mat image(depth.size(), CV_8UC1);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int r = 0; r < depth.rows; ++r) {
    for (int c = 0; c < depth.cols; ++c) {
      double d = depth.at<double>(r, c);
      if (d > 0 && opt.noise_sigma_m > 0) d = std::max(0.0, d + opt.noise_sigma_m * noise(rng));
      image.at<std::uint8_t>(r, c) =
          static_cast<std::uint8_t>(std::lround(255.0 * std::min(d / opt.depth_full_scale_m, 1.0)));
    }
  }
  return image;
}

}  // namespace c2f::sim
