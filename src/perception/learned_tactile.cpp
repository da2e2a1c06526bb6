#include "perception/learned_tactile.hpp"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "geometry/units.hpp"
#include "perception/model_error.hpp"

namespace c2f::perception {

cv::Mat tactile_features(const cv::Mat& tactile, const robot::TactileCalibration& calib) {
  check_tactile_image(tactile);
  cv::Mat small;
  cv::resize(tactile, small, cv::Size(kTactileFeatureSide, kTactileFeatureSide), 0, 0,
             cv::INTER_AREA);
  cv::Mat row(1, kTactileFeatureCount, CV_32F);
  for (int i = 0; i < kTactileFeatureSide * kTactileFeatureSide; ++i) {
    row.at<float>(0, i) = small.data[i] / 255.0f;
  }
  double max_value = 0;
  cv::minMaxLoc(tactile, nullptr, &max_value);
  // The geometric estimate with no threshold, so it is defined for every image.
  GeometricTactileEstimator geometric(0);
  const ContactPose g = geometric.estimate(tactile, calib);
  const int base = kTactileFeatureSide * kTactileFeatureSide;
  row.at<float>(0, base) = static_cast<float>(max_value / 255.0);
  row.at<float>(0, base + 1) = static_cast<float>(geometry::m_to_mm(g.depth_m));
  row.at<float>(0, base + 2) = static_cast<float>(geometry::rad_to_deg(g.angle_rad));
  return row;
}

LearnedTactileEstimator::LearnedTactileEstimator(const std::string& model_path,
                                                 int contact_threshold)
    : model_(MlpRegressor::load(model_path, kTactileModelKind, kTactileFeatureCount)),
      threshold_(contact_threshold) {
  if (model_.output_size() != 2) {
    throw ModelError(fmt::format("{}: corrupt model file (expected 2 outputs)", model_path));
  }
}

ContactPose LearnedTactileEstimator::estimate(const cv::Mat& tactile,
                                              const robot::TactileCalibration& calib) {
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
  throw std::invalid_argument(
      fmt::format("unknown tactile estimator '{}' (expected 'learned' or 'geometric')", name));
}

}  // namespace c2f::perception
