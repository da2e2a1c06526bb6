#pragma once
// The object catalogue (sim/objects.xml): each object's shape, size, mass, friction, colour.
// Body frame O of an object: origin at the centre of its footprint on the table, z up; the
// object stands on z_O = 0 and occupies 0 <= z_O <= height_m (a sphere: 0 <= z_O <= 2 r).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "geometry/angles.hpp"

namespace c2f::sim {

enum class ShapeKind { kBox, kRegularPrism, kPolygonPrism, kCylinder, kSphere };

/// "box", "regular_prism", "polygon_prism", "cylinder", "sphere".
const char* shape_name(ShapeKind kind);

/// BGR colour, 0..255 per channel.
struct Colour {
  double b = 128, g = 128, r = 128;
};

struct ObjectSpec {
  std::string name;
  ShapeKind shape = ShapeKind::kBox;
  /// Prisms (box, regular, polygon): the footprint in the body frame, counter-clockwise, convex,
  /// metres. Empty for cylinder and sphere.
  std::vector<Eigen::Vector2d> footprint_m;
  /// Cylinder and sphere radius (metres); for regular prisms the circumradius.
  double radius_m = 0;
  /// Box sides (metres), for ShapeKind::kBox.
  double size_x_m = 0, size_y_m = 0;
  int sides = 0;
  /// Height of a prism or cylinder; 2 r for a sphere.
  double height_m = 0;
  double mass_kg = 0;
  /// Coulomb friction coefficient against the table (and walls).
  double friction = 0.5;
  /// Rolling resistance as a lever arm (metres): the table resists rolling with a torque up to
  /// rolling_resistance_m x normal force. Matters for spheres (an apple is not a ball).
  double rolling_resistance_m = 0;
  Colour colour;
  /// material="glass": the realism model draws it partly see-through (the camera only).
  bool glass = false;
  /// Where it was defined ("sim/objects.xml:12").
  std::string defined_at;

  bool is_prism() const { return !footprint_m.empty(); }
  /// Half the largest extent across the footprint (bounding circle radius), metres.
  double bounding_radius_m() const;
  /// Rotational symmetry seen from above (box pi, regular N-gon 2 pi / N, round: none).
  geometry::SymmetryPeriod symmetry() const;
};

struct Catalogue {
  std::string path;
  std::vector<ObjectSpec> objects;

  /// The object named `name`, or nullptr.
  const ObjectSpec* find(const std::string& name) const;
  /// Names, comma separated, for error messages.
  std::string names() const;
};

/// Loads and validates a catalogue. Throws InputError naming file:line and the field.
/// Root element <Objects>, one <Object name shape ...> each:
///   box:            size_x_mm size_y_mm height_mm
///   regular_prism:  sides radius_mm (circumradius) height_mm
///   polygon_prism:  vertices_mm="x,y;x,y;..." (convex; any winding) height_mm
///   cylinder:       radius_mm height_mm
///   sphere:         radius_mm
/// plus mass_kg, friction, colour="#rrggbb", and optionally rolling_mm (rolling resistance).
Catalogue load_catalogue(const std::string& path);

}  // namespace c2f::sim
