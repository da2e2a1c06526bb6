#pragma once
// The contact of the tactile dome (a sphere) with a prism, in closed form.
//
// ODE hands a sphere against a convex geom to libccd's MPR, an iterative approximation that was
// ~13% of a push step. A prism is a convex polygon times an interval, so the point of it nearest
// a sphere's centre is the nearest point of the polygon (in x, y) with z clamped to the interval:
// exact, and a few dozen flops.
#include <Eigen/Core>
#include <optional>
#include <vector>

namespace c2f::sim {

/// One contact in ODE's convention for dCollide(prism, sphere): moving the prism along `normal`
/// by `depth` separates the two.
struct SpherePrismContact {
  /// Midway through the overlap, along the normal (as MPR reports it), prism frame, metres.
  Eigen::Vector3d position_m;
  /// Unit, from the sphere toward the prism, prism frame.
  Eigen::Vector3d normal;
  /// Overlap along the normal (metres, > 0).
  double depth_m = 0;
};

/// The contact of a sphere (centre p_B_m, radius radius_m, in the prism's frame B) with the
/// prism {(x, y, z): (x, y) in footprint_m, |z| <= half_height_m}, or nullopt if they do not
/// overlap (or only touch). footprint_m: convex, counter-clockwise, at least three vertices.
/// A centre inside the prism leaves through the nearest face.
std::optional<SpherePrismContact> sphere_prism_contact(const std::vector<Eigen::Vector2d>& footprint_m,
                                                       double half_height_m, const Eigen::Vector3d& p_B_m,
                                                       double radius_m);

}  // namespace c2f::sim
