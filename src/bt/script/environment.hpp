#pragma once
// What a script reads and writes: implemented by the engine over the blackboard.
#include <cstddef>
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

  // What the evaluator calls. `slot` is the name's index in the running Program's
  // variables(), so an environment used by one program only may cache per slot what a name
  // resolves to. The defaults ignore the slot and call the functions above.

  /// What a name in an expression stands for, stored in `out`: the enumerator's value when
  /// `name` is one (enumerators win, as in BT.CPP), else get(name). False (`out` unspecified)
  /// when it is neither.
  virtual bool resolve(std::size_t /*slot*/, std::string_view name, Value& out) const {
    if (const auto e = enum_value(name)) {
      out = *e;
      return true;
    }
    auto v = get(name);
    if (v) out = std::move(*v);
    return v.has_value();
  }
  /// get(name), for an assignment's target.
  virtual std::optional<Value> get_variable(std::size_t /*slot*/, std::string_view name) const { return get(name); }
  /// set(name, v), for an assignment's target.
  virtual void set_variable(std::size_t /*slot*/, std::string_view name, const Value& v) { set(name, v); }
};

}  // namespace c2f::bt::script
