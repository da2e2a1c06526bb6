#pragma once
// Port declarations: what a node type reads and writes (BehaviorTree.CPP's InputPort /
// OutputPort / BidirectionalPort and PortsList).
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "bt/string_converter.hpp"
#include "bt/type_info.hpp"

namespace c2f::bt {

enum class PortDirection { kInput, kOutput, kInOut };

/// "input", "output", "inout".
std::string_view to_string(PortDirection direction);

struct PortInfo {
  PortDirection direction = PortDirection::kInput;
  TypeInfo type = TypeInfo::any_type();
  /// Text used when the attribute is absent: a literal or "{key}". nullopt: no default.
  std::optional<std::string> default_value;
  std::string description;

  /// An input or inout port without a default must be given in the XML (checked at load).
  bool required() const { return direction != PortDirection::kOutput && !default_value; }
};

/// Port name -> declaration, ordered by name.
using PortsList = std::map<std::string, PortInfo, std::less<>>;
using PortDeclaration = std::pair<std::string, PortInfo>;

namespace detail {

template <class D>
std::string default_to_text(const D& value) {
  if constexpr (std::is_convertible_v<const D&, std::string_view>) {
    return std::string(std::string_view(value));
  } else if constexpr (HasStringConverter<D>) {
    return StringConverter<D>::to_string(value);
  } else {
    static_assert(std::is_arithmetic_v<D>, "a port default must be text, arithmetic, or have a StringConverter");
    if constexpr (std::is_same_v<D, bool>) {
      return value ? "true" : "false";
    } else if constexpr (std::is_floating_point_v<D>) {
      return StringConverter<double>::to_string(static_cast<double>(value));
    } else {
      return std::to_string(value);
    }
  }
}

template <class T>
PortDeclaration make_port(PortDirection direction, std::string name, std::optional<std::string> default_value,
                          std::string description) {
  PortInfo info;
  info.direction = direction;
  info.type = TypeInfo::of<T>();
  info.default_value = std::move(default_value);
  info.description = std::move(description);
  return {std::move(name), std::move(info)};
}

}  // namespace detail

/// A required input port (no default).
template <class T>
PortDeclaration input_port(std::string name, std::string description = {}) {
  return detail::make_port<T>(PortDirection::kInput, std::move(name), std::nullopt, std::move(description));
}

/// An input port with a default: a T (or anything with a text form) or a text such as "{key}".
template <class T, class D>
PortDeclaration input_port(std::string name, const D& default_value, std::string description) {
  return detail::make_port<T>(PortDirection::kInput, std::move(name), detail::default_to_text(default_value),
                              std::move(description));
}

/// An output port; optional in the XML (writing an unconnected output does nothing).
template <class T>
PortDeclaration output_port(std::string name, std::string description = {}) {
  return detail::make_port<T>(PortDirection::kOutput, std::move(name), std::nullopt, std::move(description));
}

/// An output port with a default key, e.g. output_port<double>("depth", "{depth}", "...").
template <class T>
PortDeclaration output_port(std::string name, std::string default_key, std::string description) {
  return detail::make_port<T>(PortDirection::kOutput, std::move(name), std::move(default_key), std::move(description));
}

/// A required read-write port (must be a blackboard key).
template <class T>
PortDeclaration bidirectional_port(std::string name, std::string description = {}) {
  return detail::make_port<T>(PortDirection::kInOut, std::move(name), std::nullopt, std::move(description));
}

template <class T, class D>
PortDeclaration bidirectional_port(std::string name, const D& default_value, std::string description) {
  return detail::make_port<T>(PortDirection::kInOut, std::move(name), detail::default_to_text(default_value),
                              std::move(description));
}

/// True for "{key}", "{@key}", "{=}" (surrounding blanks allowed); stores the key in `key`
/// ("@key" for the root form, "=" for "{=}").
bool is_blackboard_pointer(std::string_view text, std::string* key = nullptr);

}  // namespace c2f::bt
