#pragma once
// What a script reads and writes: implemented by the engine over the blackboard.
#include <cstdint>
#include <optional>
#include <string_view>

#include "bt/script/value.hpp"

namespace c2f::bt::script {

/// Variables visible to a script. Names arrive exactly as written in the script, including a
/// leading '@' for the root blackboard (`@count`); resolving scopes is the implementation's job.
class Environment {
 public:
  virtual ~Environment() = default;
  /// The entry's value; std::monostate when it exists but is empty; nullopt when it does not exist.
  virtual std::optional<Value> get(std::string_view name) const = 0;
  /// Creates or overwrites an entry. May throw ScriptError (column 0) when the entry's locked
  /// type cannot hold `v`; the evaluator adds the column.
  virtual void set(std::string_view name, const Value& v) = 0;
  /// The integer value of an enumerator name (checked before variables, as in BT.CPP).
  virtual std::optional<std::int64_t> enum_value(std::string_view) const { return std::nullopt; }
};

}  // namespace c2f::bt::script
