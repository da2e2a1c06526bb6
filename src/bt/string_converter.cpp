#include "bt/string_converter.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace c2f::bt {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\n' || s.front() == '\r'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\n' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

template <class T>
T parse_integer(std::string_view text, const char* what) {
  const std::string_view s = trim(text);
  std::string_view digits = s;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  T value{};
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size()) {
    if (ec == std::errc::result_out_of_range) throw ConversionError(fmt::format("{} '{}' is out of range", what, text));
    throw ConversionError(fmt::format("expected {}, got '{}'", what, text));
  }
  return value;
}

}  // namespace

bool StringConverter<bool>::parse(std::string_view text) {
  const std::string_view s = trim(text);
  if (s == "true" || s == "True" || s == "TRUE" || s == "1") return true;
  if (s == "false" || s == "False" || s == "FALSE" || s == "0") return false;
  throw ConversionError(fmt::format("expected true or false, got '{}'", text));
}

int StringConverter<int>::parse(std::string_view text) { return parse_integer<int>(text, "an integer"); }

unsigned StringConverter<unsigned>::parse(std::string_view text) {
  if (!trim(text).empty() && trim(text).front() == '-')
    throw ConversionError(fmt::format("expected a non-negative integer, got '{}'", text));
  return parse_integer<unsigned>(text, "a non-negative integer");
}

std::int64_t StringConverter<std::int64_t>::parse(std::string_view text) {
  return parse_integer<std::int64_t>(text, "an integer");
}

std::uint64_t StringConverter<std::uint64_t>::parse(std::string_view text) {
  if (!trim(text).empty() && trim(text).front() == '-')
    throw ConversionError(fmt::format("expected a non-negative integer, got '{}'", text));
  return parse_integer<std::uint64_t>(text, "a non-negative integer");
}

double StringConverter<double>::parse(std::string_view text) {
  std::string_view s = trim(text);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value)) {
    throw ConversionError(fmt::format("expected a number, got '{}'", text));
  }
  return value;
}

std::string StringConverter<double>::to_string(double value) { return fmt::format("{}", value); }

std::vector<std::string_view> split_semicolons(std::string_view text) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t pos = text.find(';', start);
    if (pos == std::string_view::npos) {
      parts.push_back(text.substr(start));
      break;
    }
    parts.push_back(text.substr(start, pos - start));
    start = pos + 1;
  }
  return parts;
}

std::vector<double> StringConverter<std::vector<double>>::parse(std::string_view text) {
  std::vector<double> out;
  if (trim(text).empty()) return out;
  for (std::string_view part : split_semicolons(text)) {
    try {
      out.push_back(StringConverter<double>::parse(part));
    } catch (const ConversionError&) {
      throw ConversionError(fmt::format("expected numbers separated by ';', got '{}'", text));
    }
  }
  return out;
}

std::string StringConverter<std::vector<double>>::to_string(const std::vector<double>& value) {
  return fmt::format("{}", fmt::join(value, ";"));
}

}  // namespace c2f::bt
