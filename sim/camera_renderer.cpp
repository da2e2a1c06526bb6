#include "sim/camera_renderer.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>

#include "sim/shape_mesh.hpp"

namespace c2f::sim {

namespace {

constexpr int kShift = 4;  // sub-pixel bits for fillConvexPoly
constexpr double kNear_m = 0.005;

struct Polygon {
  double depth;
  std::vector<cv::Point> pts;
  cv::Scalar colour;
};

/// Clips a polygon (camera frame) to z >= kNear_m (Sutherland-Hodgman, one plane).
std::vector<Eigen::Vector3d> clip_near(const std::vector<Eigen::Vector3d>& in) {
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Eigen::Vector3d& a = in[i];
    const Eigen::Vector3d& b = in[(i + 1) % in.size()];
    const bool ia = a.z() >= kNear_m, ib = b.z() >= kNear_m;
    if (ia) out.push_back(a);
    if (ia != ib) out.push_back(a + (b - a) * ((kNear_m - a.z()) / (b.z() - a.z())));
  }
  return out;
}

class Painter {
 public:
  Painter(const geometry::PinholeIntrinsics& K, const Eigen::Isometry3d& X_CT, const Eigen::Vector3d& p_TC,
          const Eigen::Vector3d& light_T, double gain)
      : K_(K), X_CT_(X_CT), p_TC_(p_TC), light_T_(light_T), gain_(gain) {}

  void add_solid(const ObjectSpec& spec, const Eigen::Isometry3d& X_TO, int segments) {
    for (const Face& f : shape_faces(spec, segments)) {
      const Eigen::Vector3d n_T = X_TO.linear() * f.normal;
      const Eigen::Vector3d v0_T = X_TO * f.vertices[0];
      if (n_T.dot(p_TC_ - v0_T) <= 0) continue;  // back face
      std::vector<Eigen::Vector3d> pts_T;
      for (const auto& v : f.vertices) pts_T.push_back(X_TO * v);
      add_face(pts_T, n_T, spec.colour);
    }
  }

  void add_face(const std::vector<Eigen::Vector3d>& pts_T, const Eigen::Vector3d& n_T, const Colour& colour) {
    std::vector<Eigen::Vector3d> pts_C;
    pts_C.reserve(pts_T.size());
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& p : pts_T) {
      pts_C.push_back(X_CT_ * p);
      centre += p;
    }
    centre /= double(pts_T.size());
    pts_C = clip_near(pts_C);
    if (pts_C.size() < 3) return;
    Polygon poly;
    poly.depth = (centre - p_TC_).norm();
    const double scale = double(1 << kShift);
    for (const auto& p : pts_C) {
      const double u = K_.fx_px * p.x() / p.z() + K_.cx_px;  // OpenCV convention: integer = pixel centre
      const double v = K_.fy_px * p.y() / p.z() + K_.cy_px;
      poly.pts.emplace_back(cvRound(u * scale), cvRound(v * scale));
    }
    const double lambert = std::max(0.0, n_T.dot(light_T_));
    const double shade = gain_ * (0.45 + 0.6 * lambert);
    poly.colour = cv::Scalar(std::min(255.0, colour.b * shade), std::min(255.0, colour.g * shade), std::min(255.0, colour.r * shade));
    polys_.push_back(std::move(poly));
  }

  void paint(cv::Mat& image) {
    std::stable_sort(polys_.begin(), polys_.end(), [](const Polygon& a, const Polygon& b) { return a.depth > b.depth; });
    for (const auto& p : polys_) cv::fillConvexPoly(image, p.pts, p.colour, cv::LINE_8, kShift);
  }

 private:
  const geometry::PinholeIntrinsics& K_;
  Eigen::Isometry3d X_CT_;
  Eigen::Vector3d p_TC_, light_T_;
  double gain_;
  std::vector<Polygon> polys_;
};

}  // namespace

cv::Mat render_camera(const CellSnapshot& cell, const geometry::PinholeIntrinsics& K,
                      const Eigen::Isometry3d& X_TableCamera, const Lighting& lighting) {
  const double gain = lighting.gain;
  const Eigen::Vector3d light = lighting.direction_T.normalized();
  const Eigen::Isometry3d X_CT = X_TableCamera.inverse();
  const Eigen::Vector3d p_TC = X_TableCamera.translation();
  cv::Mat image(K.height_px, K.width_px, CV_8UC3, cv::Scalar(40 * gain, 42 * gain, 45 * gain));  // floor
  const TableSpec& t = cell.table;
  // The table top is drawn first (it is below everything on it), then the solids by depth.
  {
    Painter table(K, X_CT, p_TC, light, gain);
    table.add_face({{t.x_min_m, t.y_min_m, 0}, {t.x_max_m, t.y_min_m, 0}, {t.x_max_m, t.y_max_m, 0}, {t.x_min_m, t.y_max_m, 0}},
                   {0, 0, 1}, t.colour);
    table.paint(image);
  }
  Painter painter(K, X_CT, p_TC, light, gain);
  for (const Wall& w : cell.walls) {
    Eigen::Isometry3d X_TW = Eigen::Isometry3d::Identity();
    X_TW.translate(Eigen::Vector3d(w.pose.x_m, w.pose.y_m, 0));
    X_TW.rotate(Eigen::AngleAxisd(w.pose.theta_rad, Eigen::Vector3d::UnitZ()));
    painter.add_solid(wall_spec(w), X_TW, 4);
  }
  for (const ObjectState& o : cell.objects) painter.add_solid(o.spec, o.X_TableObject, 40);
  painter.paint(image);
  return image;
}

DistortionMaps radial_distortion_maps(const geometry::PinholeIntrinsics& K, double k1) {
  DistortionMaps maps{cv::Mat(K.height_px, K.width_px, CV_32FC1), cv::Mat(K.height_px, K.width_px, CV_32FC1), {}, {}};
  for (int v = 0; v < K.height_px; ++v) {
    for (int u = 0; u < K.width_px; ++u) {
      const double xd = (u - K.cx_px) / K.fx_px, yd = (v - K.cy_px) / K.fy_px;
      // Invert x_d = x (1 + k1 |x|^2) by fixed-point iteration (converges for small k1 r^2).
      double x = xd, y = yd;
      for (int i = 0; i < 4; ++i) {
        const double f = 1 + k1 * (x * x + y * y);
        x = xd / f;
        y = yd / f;
      }
      maps.map_x.at<float>(v, u) = static_cast<float>(K.fx_px * x + K.cx_px);
      maps.map_y.at<float>(v, u) = static_cast<float>(K.fy_px * y + K.cy_px);
    }
  }
  cv::convertMaps(maps.map_x, maps.map_y, maps.fixed_xy, maps.fixed_frac, CV_16SC2);
  return maps;
}

cv::Mat apply_distortion_maps(const cv::Mat& image, const DistortionMaps& maps) {
  cv::Mat out;
  if (!maps.fixed_xy.empty()) cv::remap(image, out, maps.fixed_xy, maps.fixed_frac, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  else cv::remap(image, out, maps.map_x, maps.map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

cv::Mat apply_radial_distortion(const cv::Mat& image, const geometry::PinholeIntrinsics& K, double k1) {
  if (k1 == 0) return image;
  return apply_distortion_maps(image, radial_distortion_maps(K, k1));
}

CameraRenderer::CameraRenderer(CameraRenderOptions options, std::uint64_t seed) : options_(options), rng_(seed) {}

cv::Mat CameraRenderer::render(const CellSnapshot& cell, const geometry::PinholeIntrinsics& K,
                               const Eigen::Isometry3d& X_TableCamera) {
  Lighting lighting;
  if (options_.lighting_variation > 0) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    lighting.gain += options_.lighting_variation * u(rng_);
    lighting.direction_T.x() += 2 * options_.lighting_variation * u(rng_);
    lighting.direction_T.y() += 2 * options_.lighting_variation * u(rng_);
  }
  cv::Mat image = render_camera(cell, K, X_TableCamera, lighting);
  if (options_.noise_sigma <= 0) return image;
  const cv::Size bank_size(K.width_px + kBankMargin, K.height_px + kBankMargin);
  if (noise_up_.size() != bank_size) {
    cv::Mat noise(bank_size, CV_32FC3);
    cv::RNG cv_rng(rng_());
    cv_rng.fill(noise, cv::RNG::NORMAL, 0.0, options_.noise_sigma);
    // The positive and the negative parts, rounded: converting to 8 bits saturates the other
    // part to 0 (the same values as max(noise, 0) and max(-noise, 0) converted).
    noise.convertTo(noise_up_, CV_8UC3);
    noise.convertTo(noise_down_, CV_8UC3, -1.0);
  }
  std::uniform_int_distribution<int> offset(0, kBankMargin - 1);
  const cv::Rect roi(offset(rng_), offset(rng_), K.width_px, K.height_px);
  cv::add(image, noise_up_(roi), image);
  cv::subtract(image, noise_down_(roi), image);
  return image;
}

}  // namespace c2f::sim
