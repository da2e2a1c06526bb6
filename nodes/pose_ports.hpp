#pragma once
// Port types of the skills and their text forms (mm and degrees at the XML boundary, SI inside):
//   geometry::Pose2  "x;y;theta"   mm, mm, deg   (a planar object pose / target, table frame)
//   geometry::Pose4  "x;y;z;r"     mm, mm, mm, deg (an end-effector pose)
//   nodes::ObjectSize "l;w;h[;n]"  mm (bounding rectangle length >= width, height; n faces, from vision)
// Include this header wherever these types are used as ports or blackboard entries.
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
