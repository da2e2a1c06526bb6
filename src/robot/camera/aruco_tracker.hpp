#pragma once
// Ground truth on the real cell (as the paper): ArUco markers fixed on the objects' tops,
// seen by a fixed calibrated camera. Each marker's corners are back-projected onto the plane
// of its object's top (known height above the table), which gives the object's planar pose in
// the table frame: centre = the corners' mean, heading = the direction of the marker's x axis
// (corner 0 -> corner 1, the marker's top edge). OpenCV 4.6 aruco API.
#include <map>
#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>
#include <string>

#include "geometry/pose.hpp"
#include "robot/camera/camera_file.hpp"

namespace c2f::robot::camera {

struct MarkerObservation {
  int id = 0;
  geometry::Pose2 pose;  ///< the marker centre and heading in the table frame
  double side_m = 0;     ///< the side length measured from the back-projected corners
};

class ArucoTracker {
 public:
  /// `camera` holds T_table_camera (the fixed camera's pose in the table frame).
  /// `dictionary`: a cv::aruco::PREDEFINED_DICTIONARY_NAME, e.g. cv::aruco::DICT_4X4_50.
  ArucoTracker(CameraFile camera, int dictionary);

  /// Height of marker `id`'s plane above the table (the object's top); markers without one
  /// use `default_top_height_m`.
  void set_top_height(int id, double top_height_m) { top_height_m_[id] = top_height_m; }
  void set_default_top_height(double top_height_m) { default_top_height_m_ = top_height_m; }

  /// Every marker found in `image` (BGR or grey), by id. Markers whose corners do not hit the
  /// plane in front of the camera are skipped.
  std::map<int, MarkerObservation> detect(const cv::Mat& image) const;

 private:
  CameraFile camera_;
  cv::Ptr<cv::aruco::Dictionary> dictionary_;
  cv::Ptr<cv::aruco::DetectorParameters> parameters_;
  std::map<int, double> top_height_m_;
  double default_top_height_m_ = 0.0;
};

}  // namespace c2f::robot::camera
