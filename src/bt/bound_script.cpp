#include "bt/bound_script.hpp"

#include "bt/script/script_error.hpp"

namespace c2f::bt {

BoundScript::BoundScript(script::Program program, Blackboard::Ptr blackboard)
    : program_(std::move(program)), environment_(std::move(blackboard), program_.variables().size()) {}

BoundScript::CachedEnvironment::CachedEnvironment(Blackboard::Ptr blackboard, std::size_t variables)
    : BlackboardEnvironment(*blackboard), owner_(std::move(blackboard)), slots_(variables) {
  restamp();
}

void BoundScript::CachedEnvironment::restamp() const {
  for (Slot& s : slots_) s.resolved = false;
  enums_ = &owner_->enums();
  layout_version_ = owner_->layout_version();
  enums_version_ = enums_->version();
}

void BoundScript::CachedEnvironment::resolve_slot(Slot& s, std::string_view name) const {
  s.enumerator = enums_->script_value(name);
  s.entry = owner_->get_entry(name);
  s.resolved = true;
}

void BoundScript::CachedEnvironment::read(const Blackboard::Entry& entry, std::string_view name,
                                          script::Value& out) const {
  try {
    owner_->read_value(entry, name, out);
  } catch (const BlackboardError& e) {
    throw script::ScriptError(e.what(), 0);
  }
}

bool BoundScript::CachedEnvironment::resolve(std::size_t slot, std::string_view name, script::Value& out) const {
  if (slot >= slots_.size()) return BlackboardEnvironment::resolve(slot, name, out);
  const Slot& s = lookup(slot, name);
  if (s.enumerator) {
    out = *s.enumerator;
    return true;
  }
  if (!s.entry) return false;
  read(*s.entry, name, out);
  return true;
}

std::optional<script::Value> BoundScript::CachedEnvironment::get_variable(std::size_t slot,
                                                                          std::string_view name) const {
  if (slot >= slots_.size()) return get(name);
  const Slot& s = lookup(slot, name);
  if (!s.entry) return std::nullopt;
  script::Value v;
  read(*s.entry, name, v);
  return v;
}

void BoundScript::CachedEnvironment::set_variable(std::size_t slot, std::string_view name, const script::Value& v) {
  const Slot* s = slot < slots_.size() ? &lookup(slot, name) : nullptr;
  if (s == nullptr || !s->entry) {
    set(name, v);  // creates the entry, which changes the layout: the slot resolves again
    return;
  }
  try {
    blackboard().assign_value(*s->entry, name, v);
  } catch (const BlackboardError& e) {
    throw script::ScriptError(e.what(), 0);
  }
}

}  // namespace c2f::bt
