#include "nodes/vision.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "geometry/units.hpp"
#include "perception/segmentation.hpp"

namespace c2f::nodes {

using geometry::m_to_mm;

namespace {
std::string point_mm(const Eigen::Vector2d& p) {
  return fmt::format("({:.0f}, {:.0f})", m_to_mm(p.x()), m_to_mm(p.y()));
}

/// "at (250, -90) mm 100 x 50 mm 4 faces, cut at (300, 80) mm" for the objects seen.
std::string list_seen(const std::vector<const SeenObject*>& objects) {
  std::string text;
  for (const SeenObject* o : objects) {
    if (!text.empty()) text += "; ";
    if (o->observation) {
      text += fmt::format("at {} mm, {:.0f} x {:.0f} mm, {} faces", point_mm(o->centre_Table),
                          m_to_mm(o->observation->length_m), m_to_mm(o->observation->width_m), o->observation->faces);
    } else {
      text += fmt::format("cut by the image border, part in view at {} mm", point_mm(o->centre_Table));
    }
  }
  return text;
}

bool size_matches(const perception::ObjectObservation& obs, const ObjectExpectation& e) {
  if (e.length_m && std::abs(obs.length_m - *e.length_m) > e.size_tolerance_m) return false;
  if (e.width_m && std::abs(obs.width_m - *e.width_m) > e.size_tolerance_m) return false;
  return !e.faces || obs.faces == *e.faces;
}
}  // namespace

std::vector<SeenObject> observe_objects(robot::Robot& robot, double top_height_m) {
  const cv::Mat image = robot.camera_image();
  return observe_objects(image, robot.camera_calibration(), robot.end_effector_pose(), top_height_m);
}

std::vector<SeenObject> observe_objects(const cv::Mat& image, const robot::CameraCalibration& camera,
                                        const geometry::Pose4& X_TableFlange, double top_height_m,
                                        cv::Mat* object_mask) {
  const cv::Mat mask = perception::segment_objects(image);
  if (object_mask != nullptr) *object_mask = mask;
  std::vector<SeenObject> seen;
  for (perception::Blob& blob : perception::find_blobs(mask)) {
    const auto centre = visible_part_centre(blob, camera, X_TableFlange, top_height_m);
    if (!centre) continue;
    SeenObject o;
    o.centre_Table = *centre;
    o.apparent_size_px = std::sqrt(blob.area_px);
    if (!blob.touches_border) {
      try {
        o.observation = perception::locate_object(blob, camera, X_TableFlange, top_height_m);
      } catch (const std::invalid_argument&) {
        continue;  // a corner misses the plane: the camera is below this object's top
      }
    }
    o.blob = std::move(blob);
    seen.push_back(std::move(o));
  }
  return seen;
}

std::string ObjectExpectation::describe() const {
  std::string text = std::isfinite(radius_m)
                         ? fmt::format("within {:.0f} mm of {} mm", m_to_mm(radius_m), point_mm(near_Table))
                         : std::string("anywhere in view (no near given)");
  if (length_m || width_m) {
    text += fmt::format(", {} x {} mm (+-{:.0f})", length_m ? fmt::format("{:.0f}", m_to_mm(*length_m)) : "?",
                        width_m ? fmt::format("{:.0f}", m_to_mm(*width_m)) : "?", m_to_mm(size_tolerance_m));
  }
  if (faces) text += fmt::format(", {} faces", *faces);
  return text;
}

ObjectSelection select_object(const std::vector<SeenObject>& seen, const ObjectExpectation& expected) {
  std::vector<const SeenObject*> whole, cut;
  for (const SeenObject& o : seen) {
    if ((o.centre_Table - expected.near_Table).norm() > expected.radius_m) continue;
    if (o.observation) {
      if (size_matches(*o.observation, expected)) whole.push_back(&o);
    } else {
      cut.push_back(&o);
    }
  }
  ObjectSelection s;
  const std::vector<const SeenObject*>& matches = whole.empty() ? cut : whole;
  if (matches.size() == 1) {
    s.object = *matches.front();
    return s;
  }
  std::vector<const SeenObject*> all;
  for (const SeenObject& o : seen) all.push_back(&o);
  if (matches.empty()) {
    s.why = seen.empty()
                ? fmt::format("no object in the camera image (expected one {})", expected.describe())
                : fmt::format("no object {} among the {} seen ({})", expected.describe(), seen.size(), list_seen(all));
  } else {
    s.why = fmt::format(
        "ambiguous: {} objects {} ({}); give near and near_radius_mm (or the expected size or "
        "faces) that only the intended one matches",
        matches.size(), expected.describe(), list_seen(matches));
  }
  return s;
}

Eigen::Vector2d parse_xy_mm(const std::string& text, const std::string& port) {
  const auto semi = text.find(';');
  double v[2] = {0, 0};
  const std::string parts[2] = {semi == std::string::npos ? text : text.substr(0, semi),
                                semi == std::string::npos ? std::string() : text.substr(semi + 1)};
  for (int i = 0; i < 2; ++i) {
    const std::string& p = parts[i];
    const auto [end, ec] = std::from_chars(p.data(), p.data() + p.size(), v[i]);
    if (semi == std::string::npos || p.empty() || ec != std::errc{} || end != p.data() + p.size() ||
        !std::isfinite(v[i])) {
      throw std::invalid_argument(fmt::format("{} = '{}': expected two numbers \"a;b\" in mm", port, text));
    }
  }
  return {geometry::mm_to_m(v[0]), geometry::mm_to_m(v[1])};
}

double camera_height_m(const robot::CameraCalibration& camera, const geometry::Pose4& X_TableFlange) {
  return perception::camera_pose(camera, X_TableFlange).translation().z();
}

std::optional<perception::ObjectObservation> observe_object(robot::Robot& robot, double top_height_m, std::string* why,
                                                            double* apparent_size_px,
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

namespace c2f::nodes {

ObjectExpectation expectation_from_ports(const std::string& near, double near_radius_mm,
                                         const std::string& expected_size_mm, int expected_faces,
                                         double size_tolerance_mm, const Eigen::Vector2d& default_near_Table,
                                         double default_radius_m) {
  ObjectExpectation e;
  if (near.empty()) {
    e.near_Table = default_near_Table;
    e.radius_m = default_radius_m;
  } else {
    e.near_Table = parse_xy_mm(near, "near");
    if (!(near_radius_mm > 0))
      throw std::invalid_argument(fmt::format("near_radius_mm = {}: must be > 0", near_radius_mm));
    e.radius_m = geometry::mm_to_m(near_radius_mm);
  }
  if (!expected_size_mm.empty()) {
    const Eigen::Vector2d s = parse_xy_mm(expected_size_mm, "expected_size_mm");
    e.length_m = std::max(s.x(), s.y());
    e.width_m = std::min(s.x(), s.y());
  }
  if (expected_faces >= 0) e.faces = expected_faces;
  e.size_tolerance_m = geometry::mm_to_m(size_tolerance_mm);
  return e;
}

}  // namespace c2f::nodes
