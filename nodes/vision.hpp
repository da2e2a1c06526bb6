#pragma once
// Vision for the skills: one look through the eye-in-hand camera, every object in it (its
// rectangle on the plane of the object's top, perception/localisation.hpp), and the choice of the
// intended object from what the robot knows about it (ObjectExpectation): never simply the blob
// nearest the image centre when several objects are in view.
#include <optional>
#include <string>
#include <vector>

#include "perception/localisation.hpp"
#include "robot/robot.hpp"

namespace c2f::nodes {

/// The camera's height above the table for the end effector at `X_TableFlange`.
double camera_height_m(const robot::CameraCalibration& camera, const geometry::Pose4& X_TableFlange);

/// One object in one camera image, with the top plane at a given height.
struct SeenObject {
  perception::Blob blob;
  /// The blob's centroid on the top plane (table frame, m): the object's centre when it is whole,
  /// the centre of the part in view when it is cut by the image border (visible_part_centre).
  Eigen::Vector2d centre_Table = Eigen::Vector2d::Zero();
  /// Whole objects only: pose, rectangle and faces (perception::locate_object).
  std::optional<perception::ObjectObservation> observation;
  /// sqrt(area) in pixels (the descent's apparent size).
  double apparent_size_px = 0;
  bool cut_by_border() const { return blob.touches_border; }
};

/// Every object in the current camera image (blobs of at least SegmentationParams::min_area_px
/// whose centroid reaches the plane z = `top_height_m`), in the segmentation's order.
std::vector<SeenObject> observe_objects(robot::Robot& robot, double top_height_m);
/// The same in `image`, taken with the end effector at `X_TableFlange`; `object_mask` (if given)
/// receives the segmentation mask the blobs came from.
std::vector<SeenObject> observe_objects(const cv::Mat& image, const robot::CameraCalibration& camera,
                                        const geometry::Pose4& X_TableFlange, double top_height_m,
                                        cv::Mat* object_mask = nullptr);

/// What a skill knows about the object it is meant to act on, before seeing it: where it should
/// be (table frame) and how far from there it may be; optionally its size (bounding rectangle,
/// length >= width) within a tolerance and its face count (0 round, 3.. sides).
struct ObjectExpectation {
  Eigen::Vector2d near_Table = Eigen::Vector2d::Zero();
  double radius_m = 0.06;
  std::optional<double> length_m, width_m;
  double size_tolerance_m = 0.01;
  std::optional<int> faces;
  /// "within 60 mm of (250, -90) mm, 100 x 50 mm, 4 faces" for failure reasons; an infinite
  /// radius reads "anywhere in view".
  std::string describe() const;
};

/// The intended object among `seen`, or why there is none.
struct ObjectSelection {
  /// Set when exactly one object matches; it may be cut by the border (then move to see it whole).
  std::optional<SeenObject> object;
  std::string why;
};

/// Chooses the object `expected` describes. A whole object matches when its centre lies within
/// the radius of the expected position and its size and faces (when given) agree; an object cut
/// by the border matches when the centre of its part in view lies within the radius (its size and
/// faces are unknown). Exactly one whole match is taken (a cut neighbour reaching into the circle
/// does not make it ambiguous); with none, exactly one cut match. Several matches, or none, fail
/// with a reason that lists what was seen ("2 objects match ...: at (250, -90) and (270, 0) mm").
ObjectSelection select_object(const std::vector<SeenObject>& seen, const ObjectExpectation& expected);

/// Parses "a;b" in mm (the skills' `near` and `expected_size_mm` ports) into metres; throws
/// std::invalid_argument naming `port`.
Eigen::Vector2d parse_xy_mm(const std::string& text, const std::string& port);

/// The expectation a skill's ports give (`near`, `near_radius_mm`, `expected_size_mm`,
/// `expected_faces`, `size_tolerance_mm`, as read by the caller): with `near` empty, the object is
/// expected at `default_near_Table` within `default_radius_m` (infinite: anywhere in view).
ObjectExpectation expectation_from_ports(const std::string& near, double near_radius_mm,
                                         const std::string& expected_size_mm, int expected_faces,
                                         double size_tolerance_mm, const Eigen::Vector2d& default_near_Table,
                                         double default_radius_m);

/// One observation with the top plane at `top_height_m`; nullopt (and `why`) when no object is
/// seen or it is cut by the image border. In the second case `cut_part_centre_Table` (if given)
/// receives the centre of the part in view (visible_part_centre), where the camera can look from
/// to see the object whole; it is reset otherwise.
std::optional<perception::ObjectObservation> observe_object(
    robot::Robot& robot, double top_height_m, std::string* why = nullptr, double* apparent_size_px = nullptr,
    std::optional<Eigen::Vector2d>* cut_part_centre_Table = nullptr);

/// The centroid of `blob` (as seen with the end effector at `X_TableFlange`) on the plane
/// z = `plane_height_m`, table frame, m; nullopt when its ray misses the plane (the camera is
/// below it). For a blob cut by the image border this is the centre of the part in view: inside
/// the (convex) outline, so every point of the outline lies within its diameter of it, and a
/// camera moved above it sees the whole outline when that diameter is under the view's half-width.
std::optional<Eigen::Vector2d> visible_part_centre(const perception::Blob& blob, const robot::CameraCalibration& camera,
                                                   const geometry::Pose4& X_TableFlange, double plane_height_m);

/// The end-effector pose that puts the camera straight above `p_Table` with the flange at
/// height `z_m` and rotation `r_rad`.
geometry::Pose4 flange_above(const robot::CameraCalibration& camera, const Eigen::Vector2d& p_Table, double z_m,
                             double r_rad);

}  // namespace c2f::nodes
