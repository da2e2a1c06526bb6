#include "perception/learned_tactile.hpp"

#include <fmt/format.h>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

#include "geometry/units.hpp"
#include "perception/model_error.hpp"

namespace c2f::perception {

cv::Mat tactile_features(const cv::Mat& tactile, const robot::TactileCalibration& calib) {
  check_tactile_image(tactile);
  cv::Mat small;
  cv::resize(tactile, small, cv::Size(kTactileFeatureSide, kTactileFeatureSide), 0, 0, cv::INTER_AREA);
  cv::Mat row(1, kTactileFeatureCount, CV_32F, cv::Scalar(0));
  for (int i = 0; i < kTactileFeatureSide * kTactileFeatureSide; ++i) {
    row.at<float>(0, i) = small.data[i] / 255.0f;
  }
  double max_value = 0;
  cv::minMaxLoc(tactile, nullptr, &max_value);
  // The geometric estimate with no threshold, so it is defined for every image.
  GeometricTactileEstimator geometric(0);
  const ContactPose g = geometric.estimate(tactile, calib);

  const int n = tactile.rows;
  const double R = calib.dome_radius_m;
  const double per_level_mm = geometry::m_to_mm(calib.depth_full_scale_m) / 255.0;
  double peak_w = 0, peak_y = 0, peak_z = 0;
  double w = 0, cy = 0, cz = 0, syy = 0, szz = 0, syz = 0, area = 0;
  const double pixel_cm2 = std::pow(geometry::m_to_mm(2 * R / n) / 10, 2);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const int v = tactile.at<uchar>(r, c);
      if (v == 0) continue;
      const cv::Point2d yz = tactile_pixel_yz(r, c, n, R);
      const double y_mm = geometry::m_to_mm(yz.x), z_mm = geometry::m_to_mm(yz.y);
      w += v, cy += v * y_mm, cz += v * z_mm;
      syy += v * y_mm * y_mm, szz += v * z_mm * z_mm, syz += v * y_mm * z_mm;
      area += pixel_cm2;
      if (v >= 0.8 * max_value) peak_w += v, peak_y += v * y_mm, peak_z += v * z_mm;
    }
  }
  if (w > 0) {
    cy /= w, cz /= w;
    syy = syy / w - cy * cy, szz = szz / w - cz * cz, syz = syz / w - cy * cz;
  }
  if (peak_w > 0) peak_y /= peak_w, peak_z /= peak_w;
  // RMS distance of the reconstructed surface from the fitted plane.
  double rms = 0;
  int count = 0;
  const double tan_a = std::tan(g.angle_rad);
  double offset = 0;
  std::vector<std::pair<double, double>> surface;  // (y mm, x mm)
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const int v = tactile.at<uchar>(r, c);
      if (v == 0 || v == 255) continue;
      const cv::Point2d yz = tactile_pixel_yz(r, c, n, R);
      const double rho2 = yz.x * yz.x + yz.y * yz.y;
      if (rho2 >= R * R) continue;
      const double x_mm = geometry::m_to_mm(std::sqrt(R * R - rho2)) - v * per_level_mm;
      surface.emplace_back(geometry::m_to_mm(yz.x), x_mm + tan_a * geometry::m_to_mm(yz.x));
      offset += surface.back().second;
    }
  }
  if (!surface.empty()) {
    offset /= static_cast<double>(surface.size());
    for (const auto& [y, x] : surface) rms += (x - offset) * (x - offset), ++count;
    rms = std::sqrt(rms / count);
  }
  const double patch[kTactilePatchFeatureCount] = {max_value / 255.0,
                                                   geometry::m_to_mm(g.depth_m),
                                                   geometry::rad_to_deg(g.angle_rad),
                                                   peak_y,
                                                   peak_z,
                                                   cy,
                                                   cz,
                                                   area,
                                                   syy / 100,
                                                   szz / 100,
                                                   syz / 100,
                                                   rms,
                                                   geometry::rad_to_deg(std::asin(
                                                       std::clamp(peak_y / geometry::m_to_mm(R), -1.0, 1.0)))};
  const int base = kTactileFeatureSide * kTactileFeatureSide;
  for (int i = 0; i < kTactilePatchFeatureCount; ++i) row.at<float>(0, base + i) = static_cast<float>(patch[i]);
  return row;
}

LearnedTactileEstimator::LearnedTactileEstimator(const std::string& model_path, int contact_threshold)
    : model_(MlpRegressor::load(model_path, kTactileModelKind, kTactileFeatureCount)), threshold_(contact_threshold) {
  if (model_.output_size() != 2) {
    throw ModelError(fmt::format("{}: corrupt model file (expected 2 outputs)", model_path));
  }
}

ContactPose LearnedTactileEstimator::estimate(const cv::Mat& tactile, const robot::TactileCalibration& calib) {
  ContactPose pose;
  if (!has_contact(tactile, threshold_)) return pose;
  const cv::Mat y = model_.predict(tactile_features(tactile, calib));
  pose.in_contact = true;
  pose.depth_m = std::max(0.0, geometry::mm_to_m(y.at<float>(0, 0)));
  pose.angle_rad = geometry::deg_to_rad(y.at<float>(0, 1));
  return pose;
}

std::unique_ptr<TactileEstimator> make_tactile_estimator(const std::string& name,
                                                         const std::string& learned_model_path) {
  if (name == "geometric") return std::make_unique<GeometricTactileEstimator>();
  if (name == "learned") return std::make_unique<LearnedTactileEstimator>(learned_model_path);
  throw std::invalid_argument(fmt::format("unknown tactile estimator '{}' (expected 'learned' or 'geometric')", name));
}

}  // namespace c2f::perception
