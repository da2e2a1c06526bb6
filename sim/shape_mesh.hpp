#pragma once
// Shapes as convex polygon faces (for rendering) and as exact ray tests (for touch), in the
// object's body frame O (origin at the footprint centre on the table, z up).
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "sim/catalogue.hpp"

namespace c2f::sim {

/// A planar convex face, vertices counter-clockwise seen from outside, outward unit normal.
struct Face {
  std::vector<Eigen::Vector3d> vertices;
  Eigen::Vector3d normal;
};

/// The faces of a shape: exact for prisms; a cylinder as a `segments`-sided prism; a sphere as
/// latitude/longitude quads (`segments` around, segments/2 bands).
std::vector<Face> shape_faces(const ObjectSpec& spec, int segments = 40);

/// The faces of an upright prism over a convex counter-clockwise footprint, 0 <= z <= height.
std::vector<Face> prism_faces(const std::vector<Eigen::Vector2d>& footprint_m, double height_m);

/// Entry distance t >= 0 along the ray o + t d (d unit, body frame) into the solid, or nullopt
/// if it misses. If o is inside the solid, returns 0.
std::optional<double> ray_entry(const ObjectSpec& spec, const Eigen::Vector3d& o, const Eigen::Vector3d& d);

}  // namespace c2f::sim
