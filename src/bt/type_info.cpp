#include "bt/type_info.hpp"

#include <cxxabi.h>

#include <cstdlib>

namespace c2f::bt {

std::string TypeInfo::name(const EnumRegistry* enums) const {
  if (is_any()) return "any";
  if (is_enum_ && enums != nullptr) {
    std::string n = enums->type_name(type_);
    if (!n.empty()) return n;
  }
  return static_name_;
}

std::any TypeInfo::parse(std::string_view text, const EnumRegistry& enums) const {
  if (is_any()) return std::any(std::string(text));
  if (parse_ == nullptr) throw ConversionError("type " + static_name_ + " has no text form");
  return parse_(text, enums);
}

std::optional<script::Value> TypeInfo::to_value(const std::any& value) const {
  if (!value.has_value()) return script::Value{};
  if (is_any()) {
    if (const auto* s = std::any_cast<std::string>(&value)) return script::Value(*s);
    return std::nullopt;
  }
  if (to_value_ == nullptr) return std::nullopt;
  return to_value_(value);
}

std::optional<std::any> TypeInfo::from_value(const script::Value& value) const {
  if (is_any()) {
    if (const auto* s = std::get_if<std::string>(&value)) return std::any(*s);
    return std::nullopt;
  }
  if (from_value_ == nullptr) return std::nullopt;
  return from_value_(value);
}

std::string TypeInfo::to_string(const std::any& value, const EnumRegistry& enums) const {
  if (!value.has_value()) return "";
  if (const auto* s = std::any_cast<std::string>(&value)) return *s;
  if (to_string_ == nullptr) return "<" + static_name_ + ">";
  return to_string_(value, enums);
}

namespace detail {

std::string demangle(const std::type_info& type) {
  int status = 0;
  char* d = abi::__cxa_demangle(type.name(), nullptr, nullptr, &status);
  std::string out = (status == 0 && d != nullptr) ? std::string(d) : std::string(type.name());
  std::free(d);
  return out;
}

std::optional<std::any> convert_any(const std::any& value, const TypeInfo& from, const TypeInfo& to,
                                    const EnumRegistry& enums) {
  if (!value.has_value()) return std::nullopt;
  if (to.is_any() || value.type() == to.type()) return value;
  if (const auto* s = std::any_cast<std::string>(&value)) return to.parse(*s, enums);
  if (to.is_string()) return std::any(from.to_string(value, enums));
  if (auto v = from.to_value(value)) return to.from_value(*v);
  return std::nullopt;
}

}  // namespace detail
}  // namespace c2f::bt
