#pragma once
// Tactile contact pose ("PoseNet" in the paper) behind one interface, so a node can pick the
// learned or the geometric estimator by name. Image and frame convention: robot/calibration.hpp
// (TactileCalibration).
#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "robot/calibration.hpp"

namespace c2f::perception {

struct ContactPose {
  bool in_contact = false;
  /// Contact depth along x_S (max indentation), metres; 0 without contact.
  double depth_m = 0;
  /// Surface angle alpha: rotation about z_S from x_S to the surface's inward normal, radians;
  /// 0 without contact.
  double angle_rad = 0;
};

/// Contact is present when some pixel exceeds `threshold` (0..255).
bool has_contact(const cv::Mat& tactile, int threshold);

/// Pixel value 8 stands for 8/255 of the full-scale depth (0.16 mm at 5 mm full scale).
constexpr int kDefaultContactThreshold = 8;

class TactileEstimator {
 public:
  virtual ~TactileEstimator() = default;
  /// The contact pose from an 8-bit single-channel tactile image (square). Throws
  /// std::invalid_argument for an image of another type or shape.
  virtual ContactPose estimate(const cv::Mat& tactile, const robot::TactileCalibration& calib) = 0;
  virtual std::string name() const = 0;
};

/// "geometric" or "learned" (which loads `learned_model_path`, default
/// models/tactile_posenet.yml). Throws std::invalid_argument for another name (listing the valid
/// ones) and ModelError for a bad model file.
std::unique_ptr<TactileEstimator> make_tactile_estimator(
    const std::string& name, const std::string& learned_model_path = "models/tactile_posenet.yml");

/// The sensor-frame position (y_S, z_S) of the centre of pixel (row, col) in an n x n tactile
/// image of a dome of radius R: the image spans z_S from +R (top edge of row 0) to -R and y_S from
/// +R (left edge of column 0) to -R, pitch 2R / n (as sim/tactile_renderer.cpp samples it).
cv::Point2d tactile_pixel_yz(int row, int col, int n, double dome_radius_m);

/// Checks the image is 8-bit single-channel and square; throws std::invalid_argument otherwise.
void check_tactile_image(const cv::Mat& tactile);

}  // namespace c2f::perception
