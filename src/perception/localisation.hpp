#pragma once
// From a blob in the eye-in-hand image to the object's pose and size in the table frame.
//
// The top plane: pixels are back-projected onto the horizontal plane z = top_height_m (table
// frame) where the object's top face lies. The table's height is known (z = 0) but the object's
// height is not, so it comes from the apparent size change during the descent
// (estimate_top_height_m): an object of fixed size S seen at camera height z_c has apparent size
// f S / (z_c - h), so 1 / size is linear in z_c and its zero is the top height h.
#include <optional>
#include <vector>

#include "geometry/angles.hpp"
#include "geometry/pose.hpp"
#include "perception/segmentation.hpp"
#include "robot/calibration.hpp"

namespace c2f::perception {

/// The object seen from above: its centre (the region's centroid), its orientation in the
/// catalogue's frame (face_normal_direction_rad: a face normal for a regular polygon, a box's
/// long side; the bounding rectangle's direction for round outlines, where it means nothing),
/// and the bounding rectangle's size (length >= width), metres.
struct ObjectObservation {
  geometry::Pose2 pose;
  double length_m = 0;
  double width_m = 0;
  /// Flat faces of the outline (count_faces): 0 = round or unknown (no face to push on), else
  /// 3..kMaxFaces sides; `pose.theta_rad` is then the outward normal of one face, the others
  /// at multiples of 360° / faces for a regular polygon.
  int faces = 0;
};

/// The camera's pose in the table frame for the end effector at `X_TableFlange`.
Eigen::Isometry3d camera_pose(const robot::CameraCalibration& camera, const geometry::Pose4& X_TableFlange);

/// Where the ray through pixel `uv` meets the plane z = `plane_height_m` (table frame), or
/// nullopt when it does not (ray parallel to or pointing away from the plane).
std::optional<Eigen::Vector3d> pixel_to_plane(const robot::CameraCalibration& camera,
                                              const Eigen::Isometry3d& X_TableCamera, const Eigen::Vector2d& uv,
                                              double plane_height_m);

/// The blob seen on the plane z = `top_height_m`, with its face count (count_faces on the
/// contour) and the orientation in the catalogue's frame. The contour runs through boundary pixel
/// centres, so `pixel_growth_px` is added to the rectangle's sides to recover the region's full
/// extent: +1 for an ideal (area-sampling) camera; a renderer that fills every pixel its polygon
/// touches needs about -1 (the coarse model file stores the value calibrated on its data). Throws std::invalid_argument
/// when a corner does not reach the plane (the camera is below the top).
ObjectObservation locate_object(const Blob& blob, const robot::CameraCalibration& camera,
                                const geometry::Pose4& X_TableFlange, double top_height_m,
                                double pixel_growth_px = 1.0);

/// Beyond this offset (m) of the centroid from the rectangle's centre across the long side, the
/// orientation gets a direction (see rectangle_direction_rad).
constexpr double kCentroidOffsetForDirection_m = 0.0005;

/// The orientation of a bounding rectangle: its long side's direction in (-pi/2, pi/2], turned by
/// pi when the region's centroid lies on the rectangle's right of it (across the long side, by
/// more than kCentroidOffsetForDirection_m), so the +90° side is the centroid's. A regular
/// pentagon's rectangle alone fixes its orientation only modulo 36°; with the centroid's side it
/// is fixed modulo the pentagon's 72°. `rect_centre_from_centroid`: rectangle centre minus
/// centroid. Symmetric shapes (centroid at the centre) keep (-pi/2, pi/2].
double rectangle_direction_rad(double long_side_rad, const Eigen::Vector2d& rect_centre_from_centroid);

/// One view during a descent: the camera's height above the table and the blob's apparent
/// size (any linear measure, e.g. sqrt(area_px)).
struct ApparentSize {
  double camera_height_m = 0;
  double size_px = 0;
};

/// The object's top height (m, table frame) by least squares on 1/size = a z_c + b, or nullopt
/// with fewer than two views, heights spanning less than 1 mm, or a non-positive slope.
std::optional<double> estimate_top_height_m(const std::vector<ApparentSize>& views);

/// An orientation reported modulo the object's symmetry, in (-period/2, period/2];
/// nullopt for round objects (no orientation).
std::optional<double> orientation_modulo_symmetry(double theta_rad, geometry::SymmetryPeriod period);

}  // namespace c2f::perception
