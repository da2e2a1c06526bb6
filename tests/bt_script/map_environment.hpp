#pragma once
// A map-backed Environment for the script tests.
#include <map>
#include <string>

#include "bt/script/script.hpp"

namespace c2f::bt::script::testing {

class MapEnvironment : public Environment {
 public:
  std::optional<Value> get(std::string_view name) const override {
    const auto it = vars.find(std::string(name));
    if (it == vars.end()) return std::nullopt;
    return it->second;
  }
  void set(std::string_view name, const Value& v) override {
    const auto it = vars.find(std::string(name));
    // Types lock on first write, like the engine's blackboard.
    if (it != vars.end() && !std::holds_alternative<std::monostate>(it->second) && it->second.index() != v.index()) {
      throw ScriptError(std::string("type locked to ") + std::string(type_name(it->second)), 0);
    }
    vars[std::string(name)] = v;
  }
  std::optional<std::int64_t> enum_value(std::string_view name) const override {
    const auto it = enums.find(std::string(name));
    if (it == enums.end()) return std::nullopt;
    return it->second;
  }
  std::map<std::string, Value> vars;
  std::map<std::string, std::int64_t> enums;
};

inline Value run(const std::string& code, MapEnvironment& env) { return Program::compile(code).evaluate(env); }
inline Value run(const std::string& code) {
  MapEnvironment env;
  return run(code, env);
}

}  // namespace c2f::bt::script::testing
