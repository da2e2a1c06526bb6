#pragma once
// Enumerations known to a factory: their names convert to values in literals, in blackboard
// strings, and in scripts (`state == kLeft`), as BehaviorTree.CPP's registerScriptingEnums.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <typeindex>
#include <vector>

namespace c2f::bt {

class EnumRegistry {
 public:
  /// Registers an enum type under `type_name` with its enumerators. Enumerator names are also
  /// visible to scripts; a name registered twice with different values keeps the first value
  /// for scripts (the per-type lookup stays exact).
  void add(std::type_index type, std::string type_name,
           const std::vector<std::pair<std::string, std::int64_t>>& values);

  /// The value of enumerator `name` of `type`; accepts a decimal integer too.
  std::optional<std::int64_t> value_of(std::type_index type, std::string_view name) const;
  /// The value of enumerator `name` of any registered enum (for scripts).
  std::optional<std::int64_t> script_value(std::string_view name) const;
  /// The enumerator name of `value` in `type`, or the decimal value when unnamed.
  std::string name_of(std::type_index type, std::int64_t value) const;
  /// The registered type name, or "" when `type` is not registered.
  std::string type_name(std::type_index type) const;
  /// "A|B|C": for manifests and error messages.
  std::string names(std::type_index type) const;
  /// Incremented by every add(): lets a cache of script_value results know it is stale.
  std::uint64_t version() const { return version_; }

 private:
  struct EnumType {
    std::string type_name;
    std::vector<std::pair<std::string, std::int64_t>> values;
  };
  std::map<std::type_index, EnumType> types_;
  std::map<std::string, std::int64_t, std::less<>> script_values_;
  std::uint64_t version_ = 0;
};

}  // namespace c2f::bt
