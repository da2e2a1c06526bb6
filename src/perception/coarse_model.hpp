#pragma once
// The coarse models f and g (Johns' coarse-to-fine approach, paper §III.B): from the eye-in-hand
// image (binarised, downsampled, plus blob features) predict the end-effector → bottleneck
// transform. One model pair serves every object.
#include <optional>
#include <string>

#include "geometry/camera_model.hpp"
#include "perception/mlp_regressor.hpp"
#include "perception/segmentation.hpp"

namespace c2f::perception {

/// The bottleneck B seen from the end effector E: translation in E's frame (x, y rotated by the
/// end effector's r, z up), metres, and the yaw of B relative to E. The bottleneck is aligned
/// with the object's bounding rectangle, whose axes repeat every 90°, so `dtheta_rad` is in
/// (-pi/4, pi/4].
struct BottleneckTransform {
  double dx_m = 0;
  double dy_m = 0;
  double dz_m = 0;
  double dtheta_rad = 0;
};

inline constexpr const char* kCoarseModelKindF = "coarse_f";
inline constexpr const char* kCoarseModelKindG = "coarse_g";
/// The binarised image is resized (INTER_AREA) to this many pixels a side.
constexpr int kCoarseImageSide = 16;
constexpr int kCoarseBlobFeatureCount = 11;
constexpr int kCoarseFeatureCount = kCoarseImageSide * kCoarseImageSide + kCoarseBlobFeatureCount;
/// Outputs: dx, dy, dz (mm), cos 4 dθ, sin 4 dθ.
constexpr int kCoarseOutputCount = 5;

/// The model input row (1 x kCoarseFeatureCount, CV_32F) from a camera image, or nullopt when no
/// blob is found. `camera_height_m` is the camera's height above the table (proprioception).
/// Blob features, in the end effector's frame: the centroid's normalised image coordinates
/// (x/z, y/z), the same multiplied by the camera height, sqrt(area)/f, the rectangle's long and
/// short sides / f, cos and sin of 4x its angle, whether it touches the border, and the height.
std::optional<cv::Mat> coarse_features(const cv::Mat& image, const geometry::PinholeIntrinsics& K,
                                       double camera_height_m, const SegmentationParams& segmentation = {});

/// The training target row (1 x kCoarseOutputCount, CV_32F) for a transform, and back.
cv::Mat coarse_label(const BottleneckTransform& transform);
BottleneckTransform transform_from_output(const cv::Mat& row);

class CoarseModel {
 public:
  /// Loads model `kind` (kCoarseModelKindF or G) from `path`; throws ModelError naming the file.
  static CoarseModel load(const std::string& path, const std::string& kind);
  explicit CoarseModel(MlpRegressor regressor) : regressor_(std::move(regressor)) {}

  BottleneckTransform predict(const cv::Mat& features) const;
  const MlpRegressor& regressor() const { return regressor_; }

 private:
  MlpRegressor regressor_;
};

}  // namespace c2f::perception
