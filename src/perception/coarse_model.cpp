#include "perception/coarse_model.hpp"

#include <fmt/format.h>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "geometry/units.hpp"
#include "perception/model_error.hpp"

namespace c2f::perception {

std::optional<cv::Mat> coarse_features(const cv::Mat& image, const geometry::PinholeIntrinsics& K,
                                       double camera_height_m, const SegmentationParams& segmentation) {
  const cv::Mat mask = segment_objects(image, segmentation);
  const std::optional<Blob> blob = select_blob(mask, segmentation);
  if (!blob) return std::nullopt;

  cv::Mat row(1, kCoarseFeatureCount, CV_32F);
  cv::Mat blob_only = cv::Mat::zeros(mask.size(), CV_8UC1);
  cv::drawContours(blob_only, std::vector<std::vector<cv::Point>>{blob->contour}, 0, cv::Scalar(255), cv::FILLED);
  cv::Mat small;
  cv::resize(blob_only, small, cv::Size(kCoarseImageSide, kCoarseImageSide), 0, 0, cv::INTER_AREA);
  for (int i = 0; i < kCoarseImageSide * kCoarseImageSide; ++i) {
    row.at<float>(0, i) = small.data[i] / 255.0f;
  }
  // Image right = flange +x, image down = flange -y (geometry::downward_camera_mount).
  const double x_n = (blob->centroid_px.x - K.cx_px) / K.fx_px;
  const double y_n = -(blob->centroid_px.y - K.cy_px) / K.fy_px;
  const cv::Size2f side = blob->rect.size;
  const double long_px = std::max(side.width, side.height);
  const double short_px = std::min(side.width, side.height);
  const double angle_E = -geometry::deg_to_rad(blob->rect.angle);
  const double f[kCoarseBlobFeatureCount] = {x_n,
                                             y_n,
                                             x_n * camera_height_m,
                                             y_n * camera_height_m,
                                             std::sqrt(blob->area_px) / K.fx_px,
                                             long_px / K.fx_px,
                                             short_px / K.fx_px,
                                             std::cos(4 * angle_E),
                                             std::sin(4 * angle_E),
                                             blob->touches_border ? 1.0 : 0.0,
                                             camera_height_m};
  const int base = kCoarseImageSide * kCoarseImageSide;
  for (int i = 0; i < kCoarseBlobFeatureCount; ++i) row.at<float>(0, base + i) = static_cast<float>(f[i]);
  return row;
}

cv::Mat coarse_label(const BottleneckTransform& t) {
  cv::Mat row(1, kCoarseOutputCount, CV_32F);
  row.at<float>(0, 0) = static_cast<float>(geometry::m_to_mm(t.dx_m));
  row.at<float>(0, 1) = static_cast<float>(geometry::m_to_mm(t.dy_m));
  row.at<float>(0, 2) = static_cast<float>(geometry::m_to_mm(t.dz_m));
  row.at<float>(0, 3) = static_cast<float>(std::cos(4 * t.dtheta_rad));
  row.at<float>(0, 4) = static_cast<float>(std::sin(4 * t.dtheta_rad));
  return row;
}

BottleneckTransform transform_from_output(const cv::Mat& row) {
  BottleneckTransform t;
  t.dx_m = geometry::mm_to_m(row.at<float>(0, 0));
  t.dy_m = geometry::mm_to_m(row.at<float>(0, 1));
  t.dz_m = geometry::mm_to_m(row.at<float>(0, 2));
  t.dtheta_rad = std::atan2(row.at<float>(0, 4), row.at<float>(0, 3)) / 4;
  return t;
}

CoarseModel CoarseModel::load(const std::string& path, const std::string& kind) {
  MlpRegressor r = MlpRegressor::load(path, kind, kCoarseFeatureCount);
  if (r.output_size() != kCoarseOutputCount) {
    throw ModelError(fmt::format("{}: corrupt model file (expected {} outputs)", path, kCoarseOutputCount));
  }
  return CoarseModel(std::move(r));
}

BottleneckTransform CoarseModel::predict(const cv::Mat& features) const {
  return transform_from_output(regressor_.predict(features));
}

}  // namespace c2f::perception
