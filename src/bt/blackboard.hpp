#pragma once
// Typed key/value storage shared by the nodes of a tree, scoped per SubTree
// (BehaviorTree.CPP 4.x Blackboard semantics).
//
// Resolution of a key k in blackboard B (get_entry):
//   "@k"                          -> the root blackboard's k;
//   k stored in B                 -> that entry;
//   k remapped to parent key p    -> parent's p;
//   B auto-remaps and k is not private (does not start with '_') -> parent's k;
//   otherwise                     -> no entry.
// Creating an entry follows the same rule, so a remapped / auto-remapped key is created in the
// ancestor that owns it and the subtree sees the same entry.
//
// Types: an entry's type locks on its first typed write or declaration (a port connected to
// it at load time). Later writes must have that type, or be a safe numeric conversion, or a
// string that parses to it. Strings never lock an entry (a std::string port or write can share
// a key with any type, converting on access); an entry written with set_from_string stays
// unlocked, its text converted on every typed read, until a typed write or declaration locks it.
// (BT.CPP rejects a std::string port on a key already typed otherwise; c2f accepts it.)
#include <any>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "bt/enum_registry.hpp"
#include "bt/script/value.hpp"
#include "bt/type_info.hpp"

namespace c2f::bt {

/// A blackboard operation violated an entry's type; the message names the key and both types.
class BlackboardError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Blackboard : public std::enable_shared_from_this<Blackboard> {
 public:
  using Ptr = std::shared_ptr<Blackboard>;

  /// A locked entry holds a value of its type (or none); an unlocked one a std::string (or none).
  struct Entry {
    std::any value;                        ///< empty: declared, never written
    TypeInfo info = TypeInfo::any_type();  ///< any_type(): not locked
    std::uint64_t sequence_id = 0;         ///< incremented by every write
  };

  /// A new blackboard; `parent` for a SubTree scope (nullptr for a root).
  static Ptr create(Ptr parent = nullptr);
  ~Blackboard();
  Blackboard(const Blackboard&) = delete;
  Blackboard& operator=(const Blackboard&) = delete;

  /// Changes whenever what a key resolves to may have changed anywhere in this blackboard's
  /// family (a root and the scopes created below it): an entry created or unset, a remapping
  /// added, autoremap or the enumerators set, a scope destroyed. A cache of get_entry results
  /// (BoundScript) is valid while this stays the same. Values written do not change it.
  std::uint64_t layout_version() const { return *layout_version_; }

  Ptr parent() const { return parent_.lock(); }
  /// The top of the parent chain (itself for a root).
  Ptr root();

  /// SubTree port remapping: this scope's `internal` key is the parent's `external` key
  /// (which may itself be "@key").
  void add_remapping(std::string internal, std::string external);
  /// `_autoremap`: every non-private key not stored here resolves in the parent.
  void enable_autoremap(bool enabled);

  /// Enumerators used to convert strings of enum types (the factory's).
  void set_enums(std::shared_ptr<const EnumRegistry> enums);
  const EnumRegistry& enums() const;

  /// The entry k resolves to (see top of file), nullptr if none.
  std::shared_ptr<Entry> get_entry(std::string_view key) const;
  /// The resolved entry, created (where resolution puts it) when missing, with type `info`.
  /// If it exists, unlocked, and `info` is typed, the entry locks to `info`. Throws
  /// BlackboardError when both are typed differently and neither is a string.
  std::shared_ptr<Entry> declare(std::string_view key, const TypeInfo& info);

  template <class T>
  void set(std::string_view key, T value);
  /// A C string is stored as std::string.
  void set(std::string_view key, const char* value) { set<std::string>(key, std::string(value)); }

  /// nullopt when the entry does not exist or is empty. Throws BlackboardError when the value
  /// cannot be had as T (no safe numeric conversion, unparsable string, other type).
  template <class T>
  std::optional<T> get(std::string_view key) const;

  /// `--set KEY=VALUE`: a typed entry parses `text` (throws BlackboardError on bad text), an
  /// untyped or new one stores the string, converted on its first typed read.
  void set_from_string(std::string_view key, std::string_view text);

  /// Script access: the value as a script value (monostate when empty; nullopt when absent or
  /// not representable). Throws BlackboardError for unrepresentable non-empty entries.
  std::optional<script::Value> get_value(std::string_view key) const;
  /// Script write; a new entry takes the value's type. Throws BlackboardError on a type clash.
  void set_value(std::string_view key, const script::Value& value);

  /// get_value and set_value on an entry already resolved (by get_entry) for `key`; `key`
  /// only names it in errors. read_value stores the value in `out`.
  void read_value(const Entry& entry, std::string_view key, script::Value& out) const;
  void assign_value(Entry& entry, std::string_view key, const script::Value& value);

  /// BT.CPP unset: removes `key` from THIS scope's own storage (no remapping, no parent, no
  /// "@"); nothing when absent. Nodes holding the entry keep their copy of the pointer.
  void unset(std::string_view key);

  /// Keys stored in this scope (not its parents), sorted.
  std::vector<std::string> keys() const;
  /// The entry's text form ("" when empty), for logs and `--json`.
  std::string to_text(std::string_view key) const;

 private:
  explicit Blackboard(Ptr parent);
  void layout_changed() { ++*layout_version_; }
  /// read_value's general case (empty, unlocked non-string, or a type scripts convert).
  script::Value converted_value(const Entry& entry, std::string_view key) const;
  std::shared_ptr<Entry> find_local(std::string_view key) const;
  std::shared_ptr<Entry> create_entry(std::string_view key, const TypeInfo& info);
  void write_any(std::string_view key, std::any value, const TypeInfo& info);
  std::any read_any(std::string_view key, const TypeInfo& info, bool& found) const;

  std::weak_ptr<Blackboard> parent_;
  std::map<std::string, std::shared_ptr<Entry>, std::less<>> storage_;
  std::map<std::string, std::string, std::less<>> internal_to_external_;
  bool autoremap_ = false;
  std::shared_ptr<const EnumRegistry> enums_;
  std::shared_ptr<std::uint64_t> layout_version_;  ///< shared with the parent
};

inline void Blackboard::read_value(const Entry& entry, std::string_view key, script::Value& out) const {
  // The script's own types are read in place; the rest is converted (or refused) out of line.
  // Only an unlocked entry holds a string (strings never lock), and a locked one its type.
  if (entry.value.has_value()) {
    if (entry.info.is_any()) {
      if (const auto* s = std::any_cast<std::string>(&entry.value)) {
        out = *s;
        return;
      }
    }
    switch (entry.info.script_type()) {
      case TypeInfo::ScriptType::kBool: out = std::any_cast<bool>(entry.value); return;
      case TypeInfo::ScriptType::kInt: out = std::any_cast<std::int64_t>(entry.value); return;
      case TypeInfo::ScriptType::kDouble: out = std::any_cast<double>(entry.value); return;
      default: break;
    }
  }
  out = converted_value(entry, key);
}

template <class T>
void Blackboard::set(std::string_view key, T value) {
  static const TypeInfo info = TypeInfo::of<T>();
  write_any(key, std::any(std::move(value)), info);
}

template <class T>
std::optional<T> Blackboard::get(std::string_view key) const {
  bool found = false;
  static const TypeInfo info = TypeInfo::of<T>();
  std::any a = read_any(key, info, found);
  if (!found) return std::nullopt;
  return std::any_cast<T>(std::move(a));
}

}  // namespace c2f::bt
