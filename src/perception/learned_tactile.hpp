#pragma once
// The learned contact pose estimator: an MLP (cv::ml::ANN_MLP) on the tactile image downsampled
// plus the geometric estimate, predicting contact depth (mm) and surface angle (deg).
#include <string>

#include "perception/geometric_tactile.hpp"
#include "perception/mlp_regressor.hpp"

namespace c2f::perception {

/// Model kind in the file (models/tactile_posenet.yml).
inline constexpr const char* kTactileModelKind = "tactile_posenet";
/// The tactile image is resized (INTER_AREA) to this many pixels a side for the features.
constexpr int kTactileFeatureSide = 8;
/// Patch features after the image: see tactile_features().
constexpr int kTactilePatchFeatureCount = 13;
constexpr int kTactileFeatureCount = kTactileFeatureSide * kTactileFeatureSide + kTactilePatchFeatureCount;
/// Indices of the geometric estimate among the features (depth mm, angle deg).
constexpr int kTactileGeometricDepthIndex = kTactileFeatureSide * kTactileFeatureSide + 1;
constexpr int kTactileGeometricAngleIndex = kTactileFeatureSide * kTactileFeatureSide + 2;

/// The learned estimator's input row (1 x kTactileFeatureCount, CV_32F): the 8 x 8 image (0..1),
/// then max level / 255, geometric depth (mm) and angle (deg), the peak's y, z (mm, centroid of
/// pixels within 80 % of the max), the patch's depth-weighted centroid y, z (mm), its area
/// (cm²), its depth-weighted spread var(y), var(z), cov(y, z) (cm²), the plane fit's RMS
/// residual (mm) and asin(y_peak / R) (deg).
cv::Mat tactile_features(const cv::Mat& tactile, const robot::TactileCalibration& calib);

class LearnedTactileEstimator : public TactileEstimator {
 public:
  /// Loads the model; throws ModelError naming the file.
  explicit LearnedTactileEstimator(const std::string& model_path, int contact_threshold = kDefaultContactThreshold);
  explicit LearnedTactileEstimator(MlpRegressor model, int contact_threshold = kDefaultContactThreshold)
      : model_(std::move(model)), threshold_(contact_threshold) {}

  ContactPose estimate(const cv::Mat& tactile, const robot::TactileCalibration& calib) override;
  std::string name() const override { return "learned"; }

 private:
  MlpRegressor model_;
  int threshold_;
};

}  // namespace c2f::perception
