#include "nodes/pose_ports.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "geometry/units.hpp"

namespace c2f::bt {
namespace {

using geometry::deg_to_rad;
using geometry::m_to_mm;
using geometry::mm_to_m;
using geometry::rad_to_deg;

std::vector<double> numbers(std::string_view text, std::size_t count, const char* form) {
  const std::vector<std::string_view> parts = split_semicolons(text);
  if (parts.size() != count) {
    throw ConversionError(fmt::format("expected \"{}\" ({} numbers separated by ';'), got '{}'", form, count, text));
  }
  std::vector<double> v;
  for (std::string_view p : parts) {
    try {
      v.push_back(StringConverter<double>::parse(p));
    } catch (const ConversionError&) {
      throw ConversionError(fmt::format("expected \"{}\" with numbers, got '{}'", form, text));
    }
  }
  return v;
}

std::string num(double v) { return fmt::format("{:.6g}", v); }

}  // namespace

geometry::Pose2 StringConverter<geometry::Pose2>::parse(std::string_view text) {
  const auto v = numbers(text, 3, "x_mm;y_mm;theta_deg");
  return {mm_to_m(v[0]), mm_to_m(v[1]), deg_to_rad(v[2])};
}

std::string StringConverter<geometry::Pose2>::to_string(const geometry::Pose2& p) {
  return num(m_to_mm(p.x_m)) + ";" + num(m_to_mm(p.y_m)) + ";" + num(rad_to_deg(p.theta_rad));
}

geometry::Pose4 StringConverter<geometry::Pose4>::parse(std::string_view text) {
  const auto v = numbers(text, 4, "x_mm;y_mm;z_mm;r_deg");
  return {mm_to_m(v[0]), mm_to_m(v[1]), mm_to_m(v[2]), deg_to_rad(v[3])};
}

std::string StringConverter<geometry::Pose4>::to_string(const geometry::Pose4& p) {
  return num(m_to_mm(p.x_m)) + ";" + num(m_to_mm(p.y_m)) + ";" + num(m_to_mm(p.z_m)) + ";" + num(rad_to_deg(p.r_rad));
}

nodes::ObjectSize StringConverter<nodes::ObjectSize>::parse(std::string_view text) {
  const bool with_faces = split_semicolons(text).size() == 4;
  const auto v = numbers(text, with_faces ? 4 : 3,
                         with_faces ? "length_mm;width_mm;height_mm;faces" : "length_mm;width_mm;height_mm");
  for (int i = 0; i < 3; ++i) {
    if (!(v[i] > 0)) throw ConversionError(fmt::format("object size '{}': every extent must be > 0 mm", text));
  }
  nodes::ObjectSize size{mm_to_m(v[0]), mm_to_m(v[1]), mm_to_m(v[2])};
  if (with_faces) {
    if (v[3] != std::floor(v[3]) || v[3] == 1 || v[3] == 2 || v[3] < 0 || v[3] > 64) {
      throw ConversionError(fmt::format("object size '{}': faces must be 0 (round) or a whole number 3..64", text));
    }
    size.faces = static_cast<int>(v[3]);
  }
  return size;
}

std::string StringConverter<nodes::ObjectSize>::to_string(const nodes::ObjectSize& s) {
  return num(m_to_mm(s.length_m)) + ";" + num(m_to_mm(s.width_m)) + ";" + num(m_to_mm(s.height_m)) + ";" +
         std::to_string(s.faces);
}

}  // namespace c2f::bt
