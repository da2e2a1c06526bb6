#pragma once
// The pushed object's centre from proprioception and vision: the sensor pose, the tactile
// contact pose and the object's extent measured by the camera. Never ground truth.
#include <Eigen/Core>

#include "geometry/pose.hpp"

namespace c2f::control {

/// The object's centre in the table frame (m), assuming the sensor touches a flat face whose
/// inward normal is at `contact_angle_rad` from x_S (robot/calibration.hpp's alpha) and that the centre
/// lies `half_extent_m` (half the object's size across that face, from vision) behind the face
/// along that normal. `contact_depth_m` is the indentation along x_S (the tactile convention).
/// With a dome of radius R the face's nearest point to the dome centre is at distance
/// R - depth cos(alpha), so the centre is at p_S + (R - depth cos(alpha) + half_extent) n - o t.
/// `contact_offset_m` (o) is how far the contact lies from the face's centre along the face's
/// left tangent t (y_S turned by alpha): the sideways distance the sensor has slid along the face
/// since it touched the face's centre (TactilePusher::contact_offset_m).
Eigen::Vector2d estimate_object_centre(const geometry::Pose2& X_TableSensor, double dome_radius_m,
                                       double contact_depth_m, double contact_angle_rad, double half_extent_m,
                                       double contact_offset_m);

/// The contact offset o (see estimate_object_centre) that puts the estimated centre at
/// `p_centre`: used to carry the offset from one push to the next.
double contact_offset_for_centre(const geometry::Pose2& X_TableSensor, double dome_radius_m, double contact_depth_m,
                                 double contact_angle_rad, double half_extent_m, const Eigen::Vector2d& p_centre);

/// The contact offset o (see estimate_object_centre) after the object has turned by `turn_rad`
/// (counter-clockwise: the change of the pushed face's normal in the table frame) about its centre
/// while the dome centre, `centre_to_dome_m` from the object's centre along the face normal, held
/// its place. Turning slides the face under the dome, by about that distance times the turn: a
/// 12 deg turn of a 50 mm cube under a 20 mm dome moves the contact 9 mm along the face. Sideways
/// moves of the sensor add to o separately; a sideways slide of the object itself is not seen.
double contact_offset_after_turn_m(double offset_m, double centre_to_dome_m, double turn_rad);

/// A round object as vision measured it: a sphere resting on the table (centre at height
/// `radius_m`) or an upright cylinder, whose side is vertical where the dome touches it.
struct RoundObject {
  double radius_m = 0;
  bool sphere = false;
};

/// The horizontal distance (m) from the dome's centre to a round object's centre axis. The
/// contact normal of a round object points at its centre, so no offset along a face enters.
/// - Cylinder: as a flat face along the normal: R - depth cos(alpha) + radius.
/// - Sphere: the dome's centre, `dome_height_m` above the table, and the sphere's, `radius_m`
///   above it, are R + radius - delta apart along the line of centres, which rises at the
///   elevation phi, sin phi = (radius - dome height) / (R + radius); delta, the indentation
///   along that line, is the tactile depth's horizontal part times cos phi. The horizontal
///   distance is sqrt((R + radius - delta)^2 - (radius - dome height)^2): 2.9 mm less than the
///   flat-face figure for a 38 mm sphere touched by a 20 mm dome 20 mm above the table.
/// Precondition: radius_m > 0, dome_radius_m > 0.
double round_centre_distance_m(double dome_radius_m, double dome_height_m, double contact_depth_m,
                               double contact_angle_rad, const RoundObject& object);

/// A round object's centre in the table frame (m): the dome centre plus
/// round_centre_distance_m along the contact normal (at `contact_angle_rad` from x_S). Unlike
/// estimate_object_centre, no contact offset: the normal itself says where the centre is.
Eigen::Vector2d estimate_round_object_centre(const geometry::Pose2& X_TableSensor, double dome_radius_m,
                                             double dome_height_m, double contact_depth_m, double contact_angle_rad,
                                             const RoundObject& object);

/// The contact point on the object's surface in the table frame (the foot of the dome centre on
/// the face), same assumptions.
Eigen::Vector2d estimate_contact_point(const geometry::Pose2& X_TableSensor, double dome_radius_m,
                                       double contact_depth_m, double contact_angle_rad);

}  // namespace c2f::control
