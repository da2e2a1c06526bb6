#pragma once
// Port types of the skills and their text forms (mm and degrees at the XML boundary, SI inside):
//   geometry::Pose2  "x;y;theta"   mm, mm, deg   (a planar object pose / target, table frame)
//   geometry::Pose4  "x;y;z;r"     mm, mm, mm, deg (an end-effector pose)
//   nodes::ObjectSize "l;w;h[;n]"  mm (bounding rectangle length >= width, height; n faces, from vision)
// Include this header wherever these types are used as ports or blackboard entries.
#include <cmath>
#include <string>
#include <string_view>

#include "bt/string_converter.hpp"
#include "control/footprint.hpp"
#include "geometry/pose.hpp"

namespace c2f::nodes {

/// The object's extent as vision measured it: bounding rectangle length (>= width) and width on
/// the table, the height of its top face (metres), and its number of flat faces as in
/// control::Footprint (0 round, 4 a rectangle: the paper's model, and the default).
struct ObjectSize {
  double length_m = 0;
  double width_m = 0;
  double height_m = 0;
  int faces = 4;
  bool operator==(const ObjectSize&) const = default;
};

/// The footprint the pushing geometry works with.
inline control::Footprint footprint(const ObjectSize& s) { return {s.length_m, s.width_m, s.faces}; }

/// Whether vision saw a sphere resting on the table. CoarseReach reports one its views confirm
/// as round with length = width = height = the diameter. When its views disagree (under the
/// realistic camera errors by 1-2 %, as much as a cylinder's), its disc model reads a sphere's
/// silhouette as a disc at about the height of the sphere's centre, while an upright
/// cylinder's disc is its top: a round outline at 0.8-1.25 radii above the table is taken for
/// a sphere (the catalogue's cylinders read at 1.7-1.8 radii; a can as squat as its radius would
/// pass for a sphere).
inline bool is_sphere(const ObjectSize& s) {
  if (s.faces != 0 || !(s.width_m > 0)) return false;
  const double radius_m = s.width_m / 2;
  const bool confirmed = std::abs(s.height_m - s.length_m) < 1e-6 && std::abs(s.width_m - s.length_m) < 1e-6;
  return confirmed || (s.height_m >= 0.8 * radius_m && s.height_m <= 1.25 * radius_m);
}

}  // namespace c2f::nodes

namespace c2f::bt {

template <>
struct StringConverter<geometry::Pose2> {
  /// "x;y;theta" in mm, mm, degrees; throws ConversionError naming what was expected.
  static geometry::Pose2 parse(std::string_view text);
  static std::string to_string(const geometry::Pose2& value);
  static std::string type_name() { return "Pose2"; }
};

template <>
struct StringConverter<geometry::Pose4> {
  /// "x;y;z;r" in mm, mm, mm, degrees.
  static geometry::Pose4 parse(std::string_view text);
  static std::string to_string(const geometry::Pose4& value);
  static std::string type_name() { return "Pose4"; }
};

template <>
struct StringConverter<nodes::ObjectSize> {
  /// "length;width;height" in mm, each > 0, optionally ";faces" (0 or >= 3; default 4).
  static nodes::ObjectSize parse(std::string_view text);
  static std::string to_string(const nodes::ObjectSize& value);
  static std::string type_name() { return "ObjectSize"; }
};

}  // namespace c2f::bt
