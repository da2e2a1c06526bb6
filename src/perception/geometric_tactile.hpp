#pragma once
#include "perception/tactile_estimator.hpp"

namespace c2f::perception {

/// The contact pose from the depth map's geometry. Depth: the deepest pixel. Angle: the object's
/// surface is reconstructed where the dome is indented but not saturated
/// (x_surface = sqrt(R² - y² - z²) - delta) and fitted with a plane x = a + b y + c z by least
/// squares; a plane whose inward normal is at alpha has b = -tan(alpha). With fewer than 6 such
/// pixels the angle comes from the peak's position, y_peak = R sin(alpha). Exact for flat faces
/// up to quantisation; for curved surfaces and edges it gives the best-fitting plane.
class GeometricTactileEstimator : public TactileEstimator {
 public:
  explicit GeometricTactileEstimator(int contact_threshold = kDefaultContactThreshold)
      : threshold_(contact_threshold) {}
  ContactPose estimate(const cv::Mat& tactile, const robot::TactileCalibration& calib) override;
  std::string name() const override { return "geometric"; }

 private:
  int threshold_;
};

}  // namespace c2f::perception
