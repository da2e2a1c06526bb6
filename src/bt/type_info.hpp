#pragma once
// Run-time description of a port / blackboard entry type: its name and how it converts from
// text and to/from script values. Built from a C++ type with TypeInfo::of<T>().
#include <any>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeindex>
#include <typeinfo>

#include "bt/enum_registry.hpp"
#include "bt/script/value.hpp"
#include "bt/string_converter.hpp"

namespace c2f::bt {

/// Unlocked (`any_type()`) entries accept a value of any type; the first typed write locks them.
class TypeInfo {
 public:
  /// Returns the parsed value in a std::any holding exactly T; throws ConversionError.
  using ParseFn = std::any (*)(std::string_view text, const EnumRegistry& enums);
  /// Script view of a value holding exactly T (nullopt: not representable in scripts).
  using ToValueFn = std::optional<script::Value> (*)(const std::any& value);
  /// A value holding exactly T made from a script value (nullopt: not representable / unsafe cast).
  using FromValueFn = std::optional<std::any> (*)(const script::Value& value);
  using ToStringFn = std::string (*)(const std::any& value, const EnumRegistry& enums);

  /// What a value of this type is in scripts without a conversion: exactly bool,
  /// std::int64_t, double or std::string; kOther for every other type (see to_value).
  enum class ScriptType : std::uint8_t { kOther, kBool, kInt, kDouble, kString };

  /// The "any type" description: no locked type, no conversions.
  static TypeInfo any_type() { return TypeInfo(); }

  template <class T>
  static TypeInfo of();

  bool is_any() const { return is_any_; }
  std::type_index type() const { return type_; }
  /// "double", "string", "Pose2", the registered enum name, ... ("any" for any_type()).
  std::string name(const EnumRegistry* enums = nullptr) const;
  /// True for types a literal attribute can be converted to.
  bool parsable() const { return parse_ != nullptr; }
  bool is_string() const { return is_string_; }
  bool is_enum() const { return is_enum_; }
  ScriptType script_type() const { return script_type_; }

  /// Throws ConversionError when the text is bad or the type has no text form.
  std::any parse(std::string_view text, const EnumRegistry& enums) const;
  std::optional<script::Value> to_value(const std::any& value) const;
  std::optional<std::any> from_value(const script::Value& value) const;
  /// Text form of `value` (holding this type), "<TypeName>" when it has none.
  std::string to_string(const std::any& value, const EnumRegistry& enums) const;

 private:
  TypeInfo() : type_(typeid(void)) {}
  std::type_index type_;
  std::string static_name_;
  // is_any() and is_string() are asked on every blackboard access: flags, not type_index
  // comparisons (which may compare the mangled names).
  bool is_any_ = true;
  bool is_string_ = false;
  bool is_enum_ = false;
  ScriptType script_type_ = ScriptType::kOther;
  ParseFn parse_ = nullptr;
  ToValueFn to_value_ = nullptr;
  FromValueFn from_value_ = nullptr;
  ToStringFn to_string_ = nullptr;
};

namespace detail {

/// Converts `value` (holding `from`) into a std::any holding `to`: same type; parse of a
/// string; text form to a string; safe numeric / enum conversion. nullopt when impossible.
/// Throws ConversionError for an unparsable string.
std::optional<std::any> convert_any(const std::any& value, const TypeInfo& from, const TypeInfo& to,
                                    const EnumRegistry& enums);

/// Demangled C++ type name, for types without a StringConverter.
std::string demangle(const std::type_info& type);

/// Converts a script number/bool to T if the value fits exactly (BT.CPP's "safe cast").
template <class T>
std::optional<T> safe_numeric_cast(const script::Value& value) {
  if constexpr (std::is_same_v<T, bool>) {
    if (const bool* b = std::get_if<bool>(&value)) return *b;
    if (const auto* i = std::get_if<std::int64_t>(&value)) {
      if (*i == 0 || *i == 1) return *i == 1;
    }
    return std::nullopt;
  } else if constexpr (std::is_integral_v<T>) {
    std::int64_t i = 0;
    if (const auto* pi = std::get_if<std::int64_t>(&value)) {
      i = *pi;
    } else if (const double* d = std::get_if<double>(&value)) {
      if (!(*d >= -9.2e18 && *d <= 9.2e18) || static_cast<double>(static_cast<std::int64_t>(*d)) != *d)
        return std::nullopt;
      i = static_cast<std::int64_t>(*d);
    } else if (const bool* b = std::get_if<bool>(&value)) {
      i = *b ? 1 : 0;
    } else {
      return std::nullopt;
    }
    if constexpr (std::is_unsigned_v<T>) {
      if (i < 0 || static_cast<std::uint64_t>(i) > std::numeric_limits<T>::max()) return std::nullopt;
    } else {
      if (i < std::numeric_limits<T>::min() || i > std::numeric_limits<T>::max()) return std::nullopt;
    }
    return static_cast<T>(i);
  } else {
    static_assert(std::is_floating_point_v<T>);
    if (const double* d = std::get_if<double>(&value)) return static_cast<T>(*d);
    if (const auto* i = std::get_if<std::int64_t>(&value)) return static_cast<T>(*i);
    return std::nullopt;
  }
}

template <class T>
std::any parse_as(std::string_view text, const EnumRegistry& enums) {
  if constexpr (HasStringConverter<T>) {
    (void)enums;
    return std::any(static_cast<T>(StringConverter<T>::parse(text)));
  } else {
    static_assert(std::is_enum_v<T>);
    if (auto v = enums.value_of(std::type_index(typeid(T)), text)) return std::any(static_cast<T>(*v));
    std::string names = enums.names(std::type_index(typeid(T)));
    throw ConversionError("expected one of " + (names.empty() ? std::string("<no enumerators registered>") : names) +
                          ", got '" + std::string(text) + "'");
  }
}

}  // namespace detail

template <class T>
TypeInfo TypeInfo::of() {
  static_assert(!std::is_reference_v<T> && !std::is_const_v<T>);
  TypeInfo info;
  info.type_ = std::type_index(typeid(T));
  info.is_any_ = std::is_void_v<T>;
  info.is_string_ = std::is_same_v<T, std::string>;
  if constexpr (std::is_same_v<T, bool>) info.script_type_ = ScriptType::kBool;
  if constexpr (std::is_same_v<T, std::int64_t>) info.script_type_ = ScriptType::kInt;
  if constexpr (std::is_same_v<T, double>) info.script_type_ = ScriptType::kDouble;
  if constexpr (std::is_same_v<T, std::string>) info.script_type_ = ScriptType::kString;
  info.is_enum_ = std::is_enum_v<T>;
  if constexpr (HasStringConverter<T>) {
    info.static_name_ = StringConverter<T>::type_name();
  } else {
    info.static_name_ = detail::demangle(typeid(T));
  }
  if constexpr (HasStringConverter<T> || std::is_enum_v<T>) {
    info.parse_ = &detail::parse_as<T>;
  }
  if constexpr (HasStringConverter<T>) {
    info.to_string_ = [](const std::any& v, const EnumRegistry&) {
      return std::string(StringConverter<T>::to_string(std::any_cast<const T&>(v)));
    };
  } else if constexpr (std::is_enum_v<T>) {
    info.to_string_ = [](const std::any& v, const EnumRegistry& enums) {
      return enums.name_of(typeid(T), static_cast<std::int64_t>(std::any_cast<T>(v)));
    };
  }
  if constexpr (std::is_same_v<T, bool>) {
    info.to_value_ = [](const std::any& v) -> std::optional<script::Value> { return std::any_cast<bool>(v); };
  } else if constexpr (std::is_arithmetic_v<T>) {
    info.to_value_ = [](const std::any& v) -> std::optional<script::Value> {
      const T x = std::any_cast<T>(v);
      if constexpr (std::is_floating_point_v<T>) {
        return static_cast<double>(x);
      } else if constexpr (std::is_unsigned_v<T> && sizeof(T) >= sizeof(std::int64_t)) {
        if (x > static_cast<T>(std::numeric_limits<std::int64_t>::max())) return static_cast<double>(x);
        return static_cast<std::int64_t>(x);
      } else {
        return static_cast<std::int64_t>(x);
      }
    };
  } else if constexpr (std::is_enum_v<T>) {
    info.to_value_ = [](const std::any& v) -> std::optional<script::Value> {
      return static_cast<std::int64_t>(std::any_cast<T>(v));
    };
  } else if constexpr (std::is_same_v<T, std::string>) {
    info.to_value_ = [](const std::any& v) -> std::optional<script::Value> {
      return std::any_cast<const std::string&>(v);
    };
  }
  if constexpr (std::is_arithmetic_v<T>) {
    info.from_value_ = [](const script::Value& v) -> std::optional<std::any> {
      if (auto x = detail::safe_numeric_cast<T>(v)) return std::any(*x);
      return std::nullopt;
    };
  } else if constexpr (std::is_enum_v<T>) {
    info.from_value_ = [](const script::Value& v) -> std::optional<std::any> {
      if (auto x = detail::safe_numeric_cast<std::int64_t>(v)) return std::any(static_cast<T>(*x));
      return std::nullopt;
    };
  } else if constexpr (std::is_same_v<T, std::string>) {
    info.from_value_ = [](const script::Value& v) -> std::optional<std::any> {
      if (const auto* s = std::get_if<std::string>(&v)) return std::any(*s);
      return std::nullopt;
    };
  }
  return info;
}

}  // namespace c2f::bt
