#include "nodes/vision.hpp"

#include <cmath>

#include "perception/segmentation.hpp"

namespace c2f::nodes {

double camera_height_m(const robot::CameraCalibration& camera, const geometry::Pose4& X_TableFlange) {
  return perception::camera_pose(camera, X_TableFlange).translation().z();
}

std::optional<perception::ObjectObservation> observe_object(robot::Robot& robot, double top_height_m,
                                                            std::string* why, double* apparent_size_px,
                                                            std::optional<Eigen::Vector2d>* cut_part_centre_Table) {
  if (cut_part_centre_Table) cut_part_centre_Table->reset();
  const cv::Mat image = robot.camera_image();
  const cv::Mat mask = perception::segment_objects(image);
  const std::optional<perception::Blob> blob = perception::select_blob(mask);
  if (!blob) {
    if (why) *why = "no object in the camera image";
    return std::nullopt;
  }
  if (blob->touches_border) {
    if (why) *why = "the object is cut by the camera image border";
    if (cut_part_centre_Table) {
      *cut_part_centre_Table =
          visible_part_centre(*blob, robot.camera_calibration(), robot.end_effector_pose(), top_height_m);
    }
    return std::nullopt;
  }
  if (apparent_size_px) *apparent_size_px = std::sqrt(blob->area_px);
  try {
    return perception::locate_object(*blob, robot.camera_calibration(), robot.end_effector_pose(), top_height_m);
  } catch (const std::exception& e) {
    if (why) *why = e.what();
    return std::nullopt;
  }
}

std::optional<Eigen::Vector2d> visible_part_centre(const perception::Blob& blob, const robot::CameraCalibration& camera,
                                                   const geometry::Pose4& X_TableFlange, double plane_height_m) {
  const auto p = perception::pixel_to_plane(camera, perception::camera_pose(camera, X_TableFlange),
                                            {blob.centroid_px.x, blob.centroid_px.y}, plane_height_m);
  if (!p) return std::nullopt;
  return p->head<2>();
}

geometry::Pose4 flange_above(const robot::CameraCalibration& camera, const Eigen::Vector2d& p_Table, double z_m,
                             double r_rad) {
  // The camera's horizontal offset on the flange, rotated by r.
  const Eigen::Vector3d o = camera.X_FlangeCamera.translation();
  const double c = std::cos(r_rad), s = std::sin(r_rad);
  return {p_Table.x() - (c * o.x() - s * o.y()), p_Table.y() - (s * o.x() + c * o.y()), z_m, r_rad};
}

}  // namespace c2f::nodes
