#include "bt/script/value.hpp"

#include <fmt/format.h>

namespace c2f::bt::script {

bool truthy(const Value& value) {
  struct Visitor {
    bool operator()(std::monostate) const { return false; }
    bool operator()(bool b) const { return b; }
    bool operator()(std::int64_t i) const { return i != 0; }
    bool operator()(double d) const { return d != 0.0; }
    bool operator()(const std::string& s) const { return !s.empty() && s != "false" && s != "0"; }
  };
  return std::visit(Visitor{}, value);
}

std::string to_string(const Value& value) {
  struct Visitor {
    std::string operator()(std::monostate) const { return {}; }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return fmt::format("{}", i); }
    std::string operator()(double d) const { return fmt::format("{}", d); }
    std::string operator()(const std::string& s) const { return s; }
  };
  return std::visit(Visitor{}, value);
}

std::string_view type_name(const Value& value) {
  static constexpr std::string_view kNames[] = {"empty", "bool", "int", "double", "string"};
  return kNames[value.index()];
}

}  // namespace c2f::bt::script
