#include "bt/blackboard_environment.hpp"

#include "bt/script/script_error.hpp"

namespace c2f::bt {

std::optional<script::Value> BlackboardEnvironment::get(std::string_view name) const {
  try {
    return blackboard_.get_value(name);
  } catch (const BlackboardError& e) {
    throw script::ScriptError(e.what(), 0);
  }
}

void BlackboardEnvironment::set(std::string_view name, const script::Value& v) {
  try {
    blackboard_.set_value(name, v);
  } catch (const BlackboardError& e) {
    throw script::ScriptError(e.what(), 0);
  }
}

std::optional<std::int64_t> BlackboardEnvironment::enum_value(std::string_view name) const {
  return blackboard_.enums().script_value(name);
}

}  // namespace c2f::bt
