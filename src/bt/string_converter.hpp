#pragma once
// Text <-> value conversion of port types: the customization point of BehaviorTree.CPP's
// convertFromString. Specialise StringConverter<T> for a new port type, e.g. in nodes/:
//
//   template <> struct c2f::bt::StringConverter<Pose2> {
//     static Pose2 parse(std::string_view text);        // throws ConversionError
//     static std::string to_string(const Pose2& value);
//     static std::string type_name() { return "Pose2"; }
//   };
//
// Enums need no specialisation: register their names on the Factory (Factory::register_enum).
#include <concepts>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace c2f::bt {

/// A text could not be converted. The message says what was expected ("expected a double, got 'x'").
class ConversionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Primary template: deliberately undefined. A type is "convertible" when it is specialised.
template <class T>
struct StringConverter;

/// True when StringConverter<T> is specialised with parse (and to_string, type_name).
template <class T>
concept HasStringConverter = requires(std::string_view text, const T& value) {
  { StringConverter<T>::parse(text) } -> std::convertible_to<T>;
  { StringConverter<T>::to_string(value) } -> std::convertible_to<std::string>;
  { StringConverter<T>::type_name() } -> std::convertible_to<std::string>;
};

/// "true"/"false"/"1"/"0" (also "True", "TRUE", "False", "FALSE").
template <>
struct StringConverter<bool> {
  static bool parse(std::string_view text);
  static std::string to_string(bool value) { return value ? "true" : "false"; }
  static std::string type_name() { return "bool"; }
};

/// Decimal integers (surrounding blanks allowed); out-of-range is an error.
template <>
struct StringConverter<int> {
  static int parse(std::string_view text);
  static std::string to_string(int value) { return std::to_string(value); }
  static std::string type_name() { return "int"; }
};

template <>
struct StringConverter<unsigned> {
  static unsigned parse(std::string_view text);
  static std::string to_string(unsigned value) { return std::to_string(value); }
  static std::string type_name() { return "unsigned"; }
};

template <>
struct StringConverter<std::int64_t> {
  static std::int64_t parse(std::string_view text);
  static std::string to_string(std::int64_t value) { return std::to_string(value); }
  static std::string type_name() { return "int64"; }
};

template <>
struct StringConverter<std::uint64_t> {
  static std::uint64_t parse(std::string_view text);
  static std::string to_string(std::uint64_t value) { return std::to_string(value); }
  static std::string type_name() { return "uint64"; }
};

/// Decimal or scientific notation; "nan"/"inf" are rejected.
template <>
struct StringConverter<double> {
  static double parse(std::string_view text);
  /// Shortest text that reads back to the same double.
  static std::string to_string(double value);
  static std::string type_name() { return "double"; }
};

template <>
struct StringConverter<std::string> {
  static std::string parse(std::string_view text) { return std::string(text); }
  static std::string to_string(const std::string& value) { return value; }
  static std::string type_name() { return "string"; }
};

/// "a;b;c" (blanks around numbers allowed); "" is the empty vector.
template <>
struct StringConverter<std::vector<double>> {
  static std::vector<double> parse(std::string_view text);
  static std::string to_string(const std::vector<double>& value);
  static std::string type_name() { return "vector<double>"; }
};

/// Splits "a;b;c" at ';' (no trimming). Helper for converters of composite types.
std::vector<std::string_view> split_semicolons(std::string_view text);

}  // namespace c2f::bt
