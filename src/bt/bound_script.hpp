#pragma once
// A script bound to one node's blackboard scope: what Script, ScriptCondition, Precondition and
// the `_skipIf` / `_post` ... attributes evaluate, tick after tick.
#include <cstdint>
#include <optional>
#include <vector>

#include "bt/blackboard.hpp"
#include "bt/blackboard_environment.hpp"
#include "bt/script/program.hpp"

namespace c2f::bt {

/// Evaluates `program` against `blackboard` with exactly the results of
/// `program.evaluate(BlackboardEnvironment(*blackboard))`, but resolves each of the program's
/// names once: whether it is an enumerator and which entry it stands for are remembered per
/// name (Program::variables) and looked up again only when the blackboard family's
/// layout_version() or the enumerators' version() has changed. A tick then costs no string
/// lookup. Not thread-safe, as the Blackboard.
class BoundScript {
 public:
  /// Precondition: blackboard != nullptr.
  BoundScript(script::Program program, Blackboard::Ptr blackboard);

  /// Runs every statement; returns the value of the last. Throws script::ScriptError.
  script::Value evaluate() { return program_.evaluate(environment_); }
  const script::Program& program() const { return program_; }

 private:
  /// The BlackboardEnvironment with the per-name cache on the evaluator's slot functions.
  class CachedEnvironment final : public BlackboardEnvironment {
   public:
    CachedEnvironment(Blackboard::Ptr blackboard, std::size_t variables);
    bool resolve(std::size_t slot, std::string_view name, script::Value& out) const override;
    std::optional<script::Value> get_variable(std::size_t slot, std::string_view name) const override;
    void set_variable(std::size_t slot, std::string_view name, const script::Value& v) override;

   private:
    struct Slot {
      bool resolved = false;
      std::optional<std::int64_t> enumerator;    ///< the name's value as an enumerator
      std::shared_ptr<Blackboard::Entry> entry;  ///< what get_entry(name) gave; null: none
    };
    /// The slot, (re)resolved if the layout or the enumerators changed since it was filled.
    const Slot& lookup(std::size_t slot, std::string_view name) const {
      if (owner_->layout_version() != layout_version_ || enums_->version() != enums_version_) restamp();
      Slot& s = slots_[slot];
      if (!s.resolved) resolve_slot(s, name);
      return s;
    }
    /// Forgets every slot; remembers the current versions.
    void restamp() const;
    void resolve_slot(Slot& s, std::string_view name) const;
    void read(const Blackboard::Entry& entry, std::string_view name, script::Value& out) const;

    Blackboard::Ptr owner_;  ///< keeps the scope BlackboardEnvironment refers to alive
    mutable std::vector<Slot> slots_;
    /// What the slots were resolved against (set_enums changes the layout version too).
    mutable const EnumRegistry* enums_ = nullptr;
    mutable std::uint64_t layout_version_ = 0;
    mutable std::uint64_t enums_version_ = 0;
  };

  script::Program program_;
  CachedEnvironment environment_;
};

}  // namespace c2f::bt
