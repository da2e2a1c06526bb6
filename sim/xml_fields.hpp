#pragma once
// Reading typed attributes from tinyxml2 elements with errors that name file:line and the field.
// Units are converted by the caller (attributes carry their unit in the name: x_mm, theta_deg).
#include <tinyxml2.h>

#include <optional>
#include <string>
#include <vector>

#include "sim/input_error.hpp"

namespace c2f::sim {

/// A closed interval [lo, hi]; lo == hi for a fixed value.
struct Range {
  double lo = 0;
  double hi = 0;
  bool fixed() const { return lo == hi; }
  Range scaled(double factor) const { return {lo * factor, hi * factor}; }
};

/// Where an element came from, for error messages.
struct XmlSource {
  std::string path;
  std::string where(const tinyxml2::XMLElement& e) const;  // "path:line"
  [[noreturn]] void fail(const tinyxml2::XMLElement& e, const std::string& field, const std::string& message) const;
};

/// Loads an XML document; throws InputError naming the file (and line) when it cannot.
void load_xml(tinyxml2::XMLDocument& doc, const std::string& path);

std::optional<std::string> text_attr(const tinyxml2::XMLElement& e, const char* name);
std::string required_text(const XmlSource& src, const tinyxml2::XMLElement& e, const char* name);

/// A finite number; `default_value` when absent (nullopt: required).
double number_attr(const XmlSource& src, const tinyxml2::XMLElement& e, const char* name,
                   std::optional<double> default_value = std::nullopt);
int int_attr(const XmlSource& src, const tinyxml2::XMLElement& e, const char* name,
             std::optional<int> default_value = std::nullopt);

/// "v" (fixed) or "lo..hi" (uniform range, lo <= hi).
Range range_attr(const XmlSource& src, const tinyxml2::XMLElement& e, const char* name,
                 std::optional<Range> default_value = std::nullopt);

/// "a;b;c" with exactly `count` numbers (count 0: any number >= 1).
std::vector<double> tuple_attr(const XmlSource& src, const tinyxml2::XMLElement& e, const char* name,
                               std::size_t count);

/// Parses one number with no trailing garbage; nullopt on failure.
std::optional<double> parse_number(const std::string& text);
/// Parses "a;b;c" into numbers; nullopt if any is not a number.
std::optional<std::vector<double>> parse_tuple(const std::string& text);

/// Rejects attributes not in `allowed`, suggesting nothing fancy: names the bad one.
void check_attributes(const XmlSource& src, const tinyxml2::XMLElement& e, const std::vector<std::string>& allowed);

}  // namespace c2f::sim
