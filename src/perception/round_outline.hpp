#pragma once
// Round outlines seen from above: a cylinder's top disc or a sphere's silhouette. A disc at
// height h has an apparent size proportional to 1 / (z_c - h); a sphere's silhouette is the
// tangent cone from the camera (half-angle asin(r / D), D the distance to the centre), which the
// disc model reads as a disc of radius r / k at some height above the centre, k > 1 the slope
// of sqrt(D² - r²) in z_c: the size comes out several percent small. A sphere resting on the
// table has one unknown (r, with its centre at height r), so each view alone gives r; the views
// agree for a sphere and disagree for a cylinder, which tells them apart without knowing the
// object's type.
#include <optional>
#include <vector>

#include "perception/localisation.hpp"

namespace c2f::perception {

/// The views' radii may differ by at most this fraction for a sphere. Measured on the simulated
/// camera (`c2f eval coarse`, 50 mm probe rise): the apple's two views agree within 0.7 %; the
/// catalogue's cylinders (height / radius 1.7-1.8) differ by 2.3-2.9 %. A cylinder whose height
/// is near 1.3 radii would pass for a sphere, its size then some 5 % large.
constexpr double kSphereViewAgreement = 0.01;

/// The radius (m) of a sphere resting on the table (centre at height r) whose silhouette,
/// seen by a camera on the vertical through its centre at height `camera_height_m`, has the
/// half-angle tangent `tan_half_angle` (outline radius px / focal length px):
/// tan a = r / sqrt((z_c - r)² - r²), so r = t z_c (sqrt(1 + t²) - t).
/// Precondition: camera_height_m > 0, tan_half_angle > 0.
double sphere_radius_from_view_m(double camera_height_m, double tan_half_angle);

/// The radius (m) of a sphere resting on the table that explains every view (`size_px` = the
/// outline's diameter in pixels, camera on the vertical through the centre, focal length
/// `focal_px`), or nullopt when the views disagree by more than `agreement` (relative), there
/// are fewer than two views at heights 1 mm apart, or a size is not positive: then the outline
/// is not a sphere's (a cylinder's top disc: use the disc model, outline_height_from_two_views).
std::optional<double> sphere_on_table_radius_m(const std::vector<ApparentSize>& views, double focal_px,
                                               double agreement = kSphereViewAgreement);

}  // namespace c2f::perception
