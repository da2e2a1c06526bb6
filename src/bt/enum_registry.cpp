#include "bt/enum_registry.hpp"

#include "bt/string_converter.hpp"

namespace c2f::bt {

void EnumRegistry::add(std::type_index type, std::string type_name,
                       const std::vector<std::pair<std::string, std::int64_t>>& values) {
  EnumType& e = types_[type];
  e.type_name = std::move(type_name);
  e.values = values;
  for (const auto& [name, value] : values) script_values_.emplace(name, value);
  ++version_;
}

std::optional<std::int64_t> EnumRegistry::value_of(std::type_index type, std::string_view name) const {
  const auto it = types_.find(type);
  if (it != types_.end()) {
    for (const auto& [n, v] : it->second.values) {
      if (n == name) return v;
    }
  }
  try {
    return StringConverter<std::int64_t>::parse(name);
  } catch (const ConversionError&) {
    return std::nullopt;
  }
}

std::optional<std::int64_t> EnumRegistry::script_value(std::string_view name) const {
  const auto it = script_values_.find(name);
  if (it == script_values_.end()) return std::nullopt;
  return it->second;
}

std::string EnumRegistry::name_of(std::type_index type, std::int64_t value) const {
  const auto it = types_.find(type);
  if (it != types_.end()) {
    for (const auto& [n, v] : it->second.values) {
      if (v == value) return n;
    }
  }
  return std::to_string(value);
}

std::string EnumRegistry::type_name(std::type_index type) const {
  const auto it = types_.find(type);
  return it == types_.end() ? std::string() : it->second.type_name;
}

std::string EnumRegistry::names(std::type_index type) const {
  std::string out;
  const auto it = types_.find(type);
  if (it == types_.end()) return out;
  for (const auto& [n, v] : it->second.values) {
    if (!out.empty()) out += '|';
    out += n;
  }
  return out;
}

}  // namespace c2f::bt
