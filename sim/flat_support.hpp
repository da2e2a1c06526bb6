#pragma once
// Which bottom vertices of a prism resting flat on the table need a contact.
//
// ODE's convex/plane collider gives one contact per bottom vertex (a hexagon 6, an octagon 8), and
// the quick-step solver's cost grows with the contact rows. For a prism whose footprint is a
// regular polygon with an even number of sides, the alternate vertices carry it the same way as
// all of them: the load centre of a flat base is set by equilibrium, so under translation the
// friction resultant (mu N through that centre) is the same; every vertex is at the same radius,
// so the friction torque of a spin about the centre (mu N R) is the same too; and three contacts
// split the load determinately, where six or eight leave it to the solver.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>
#include <vector>

namespace c2f::sim {

/// The alternate (even-index) vertices of a footprint, if they can stand in for all of them on
/// a flat-resting prism; empty to keep every vertex.
///
/// `footprint_m`: convex, counter-clockwise, metres, centred on its area centroid (as
/// ObjectSpec::footprint_m). The subset is returned (indices into footprint_m, ascending) only if
///   - the footprint has an even number of vertices and the subset at least three,
///   - the subset's mean is the centroid (equal loads are an equilibrium of the flat base),
///   - every vertex of the footprint is at the same distance from the centroid,
///   - the subset's support polygon keeps the centroid at least half as far from its edges as
///     the footprint does (the load centre of a push at height h with friction mu moves by
///     mu h toward the edge; pushes at 20 mm with mu ~0.45 move it 9 mm, far inside either).
/// Tolerances are relative to the circumradius (1e-9).
std::vector<int> flat_support_vertices(const std::vector<Eigen::Vector2d>& footprint_m);

/// True if `points_T` (table frame, metres) are the prism's bottom vertices, every one of them and
/// in footprint order, each within `tol_m`: the contacts ODE's convex/plane collider gives (one
/// per vertex below the plane, in vertex order, bottom face first) when the prism rests flat.
/// A tilted prism (a vertex lifted) or any other set of points gives false. X_TB: the body frame
/// B (centre of mass, bottom face at z = -half_height_m) in the table frame.
bool are_bottom_vertices(const std::vector<Eigen::Vector2d>& footprint_m, double half_height_m,
                         const Eigen::Isometry3d& X_TB, std::span<const Eigen::Vector3d> points_T, double tol_m = 1e-9);

/// Distance from the origin to the nearest edge line of a convex counter-clockwise polygon
/// (metres; negative if the origin is outside).
double inradius_about_origin(const std::vector<Eigen::Vector2d>& polygon_m);

}  // namespace c2f::sim
