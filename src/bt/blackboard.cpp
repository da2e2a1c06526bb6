#include "bt/blackboard.hpp"

#include <fmt/format.h>

namespace c2f::bt {
namespace {

bool is_private_key(std::string_view key) { return !key.empty() && key.front() == '_'; }

const EnumRegistry& empty_enums() {
  static const EnumRegistry registry;
  return registry;
}

/// The entry type a script value creates.
TypeInfo type_of_value(const script::Value& v) {
  if (std::holds_alternative<bool>(v)) return TypeInfo::of<bool>();
  if (std::holds_alternative<std::int64_t>(v)) return TypeInfo::of<std::int64_t>();
  if (std::holds_alternative<double>(v)) return TypeInfo::of<double>();
  return TypeInfo::any_type();  // strings (and empty) do not lock
}

std::any any_of_value(const script::Value& v) {
  if (const auto* b = std::get_if<bool>(&v)) return *b;
  if (const auto* i = std::get_if<std::int64_t>(&v)) return *i;
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  return {};
}

}  // namespace

Blackboard::Blackboard(Ptr parent)
    : parent_(parent), layout_version_(parent ? parent->layout_version_ : std::make_shared<std::uint64_t>(0)) {}

// Keys that resolved through this scope (remapped, autoremapped, "@") no longer do.
Blackboard::~Blackboard() { layout_changed(); }

Blackboard::Ptr Blackboard::create(Ptr parent) {
  Ptr bb(new Blackboard(parent));
  if (parent) bb->enums_ = parent->enums_;
  return bb;
}

Blackboard::Ptr Blackboard::root() {
  Ptr b = shared_from_this();
  while (Ptr p = b->parent()) b = p;
  return b;
}

void Blackboard::add_remapping(std::string internal, std::string external) {
  internal_to_external_[std::move(internal)] = std::move(external);
  layout_changed();
}

void Blackboard::enable_autoremap(bool enabled) {
  autoremap_ = enabled;
  layout_changed();
}

void Blackboard::set_enums(std::shared_ptr<const EnumRegistry> enums) {
  enums_ = std::move(enums);
  layout_changed();
}

const EnumRegistry& Blackboard::enums() const { return enums_ ? *enums_ : empty_enums(); }

std::shared_ptr<Blackboard::Entry> Blackboard::find_local(std::string_view key) const {
  const auto it = storage_.find(key);
  return it == storage_.end() ? nullptr : it->second;
}

std::shared_ptr<Blackboard::Entry> Blackboard::get_entry(std::string_view key) const {
  if (!key.empty() && key.front() == '@') {
    const Blackboard* b = this;
    while (Ptr p = b->parent()) b = p.get();
    return b->find_local(key.substr(1));
  }
  if (auto e = find_local(key)) return e;
  if (Ptr p = parent()) {
    const auto it = internal_to_external_.find(key);
    if (it != internal_to_external_.end()) return p->get_entry(it->second);
    if (autoremap_ && !is_private_key(key)) return p->get_entry(key);
  }
  return nullptr;
}

std::shared_ptr<Blackboard::Entry> Blackboard::create_entry(std::string_view key, const TypeInfo& info) {
  if (!key.empty() && key.front() == '@') return root()->create_entry(key.substr(1), info);
  if (auto e = find_local(key)) return e;
  if (Ptr p = parent()) {
    const auto it = internal_to_external_.find(key);
    if (it != internal_to_external_.end()) return p->create_entry(it->second, info);
    if (autoremap_ && !is_private_key(key)) return p->create_entry(key, info);
  }
  auto entry = std::make_shared<Entry>();
  if (!info.is_string()) entry->info = info;
  storage_.emplace(std::string(key), entry);
  layout_changed();
  return entry;
}

std::shared_ptr<Blackboard::Entry> Blackboard::declare(std::string_view key, const TypeInfo& info) {
  auto entry = get_entry(key);
  if (!entry) return create_entry(key, info);
  if (info.is_any() || info.is_string()) return entry;
  if (entry->info.is_any()) {
    // Lock it; a string already stored must parse as the new type.
    if (entry->value.has_value()) {
      try {
        entry->value = info.parse(std::any_cast<const std::string&>(entry->value), enums());
      } catch (const std::exception& e) {
        throw BlackboardError(fmt::format("entry '{}' holds '{}', which is not a {}: {}", key,
                                          std::any_cast<const std::string&>(entry->value), info.name(&enums()),
                                          e.what()));
      }
    }
    entry->info = info;
    return entry;
  }
  if (entry->info.type() != info.type()) {
    throw BlackboardError(
        fmt::format("entry '{}' has type {}, not {}", key, entry->info.name(&enums()), info.name(&enums())));
  }
  return entry;
}

void Blackboard::write_any(std::string_view key, std::any value, const TypeInfo& info) {
  auto entry = get_entry(key);
  if (!entry) entry = create_entry(key, info);
  if (entry->info.is_any()) {
    if (!info.is_string()) entry->info = info;
    entry->value = std::move(value);
    ++entry->sequence_id;
    return;
  }
  if (entry->info.type() == info.type()) {
    entry->value = std::move(value);
    ++entry->sequence_id;
    return;
  }
  std::optional<std::any> converted;
  try {
    converted = detail::convert_any(value, info, entry->info, enums());
  } catch (const std::exception& e) {
    throw BlackboardError(
        fmt::format("cannot write to entry '{}' of type {}: {}", key, entry->info.name(&enums()), e.what()));
  }
  if (!converted) {
    throw BlackboardError(fmt::format("cannot write a {} to entry '{}' of type {}", info.name(&enums()), key,
                                      entry->info.name(&enums())));
  }
  entry->value = std::move(*converted);
  ++entry->sequence_id;
}

std::any Blackboard::read_any(std::string_view key, const TypeInfo& info, bool& found) const {
  found = false;
  auto entry = get_entry(key);
  if (!entry || !entry->value.has_value()) return {};
  if (entry->value.type() == info.type()) {
    found = true;
    return entry->value;
  }
  const TypeInfo from = entry->info.is_any() ? TypeInfo::of<std::string>() : entry->info;
  std::optional<std::any> converted;
  try {
    converted = detail::convert_any(entry->value, from, info, enums());
  } catch (const std::exception& e) {
    throw BlackboardError(fmt::format("entry '{}' cannot be read as {}: {}", key, info.name(&enums()), e.what()));
  }
  if (!converted) {
    throw BlackboardError(fmt::format("entry '{}' holds a {}, which cannot be read as {}", key, from.name(&enums()),
                                      info.name(&enums())));
  }
  found = true;
  return std::move(*converted);
}

void Blackboard::set_from_string(std::string_view key, std::string_view text) {
  write_any(key, std::any(std::string(text)), TypeInfo::of<std::string>());
}

std::optional<script::Value> Blackboard::get_value(std::string_view key) const {
  auto entry = get_entry(key);
  if (!entry) return std::nullopt;
  script::Value v;
  read_value(*entry, key, v);
  return v;
}

script::Value Blackboard::converted_value(const Entry& entry, std::string_view key) const {
  if (!entry.value.has_value()) return script::Value{};
  auto v = entry.info.to_value(entry.value);
  if (!v) {
    throw BlackboardError(
        fmt::format("entry '{}' of type {} cannot be used in a script", key, entry.info.name(&enums())));
  }
  return std::move(*v);
}

void Blackboard::set_value(std::string_view key, const script::Value& value) {
  auto entry = get_entry(key);
  if (!entry) entry = create_entry(key, type_of_value(value));
  assign_value(*entry, key, value);
}

void Blackboard::assign_value(Entry& entry, std::string_view key, const script::Value& value) {
  if (std::holds_alternative<std::monostate>(value)) {
    entry.value.reset();
    ++entry.sequence_id;
    return;
  }
  if (entry.info.is_any()) {
    if (!std::holds_alternative<std::string>(value)) entry.info = type_of_value(value);
    entry.value = any_of_value(value);
    ++entry.sequence_id;
    return;
  }
  std::optional<std::any> converted = entry.info.from_value(value);
  if (!converted) {
    if (const auto* s = std::get_if<std::string>(&value)) {
      try {
        converted = entry.info.parse(*s, enums());
      } catch (const std::exception& e) {
        throw BlackboardError(fmt::format("cannot assign '{}' to entry '{}' of type {}: {}", *s, key,
                                          entry.info.name(&enums()), e.what()));
      }
    }
  }
  if (!converted) {
    throw BlackboardError(fmt::format("cannot assign {} {} to entry '{}' of type {}", script::type_name(value),
                                      script::to_string(value), key, entry.info.name(&enums())));
  }
  entry.value = std::move(*converted);
  ++entry.sequence_id;
}

void Blackboard::unset(std::string_view key) {
  const auto it = storage_.find(key);
  if (it != storage_.end()) {
    storage_.erase(it);
    layout_changed();
  }
}

std::vector<std::string> Blackboard::keys() const {
  std::vector<std::string> out;
  out.reserve(storage_.size());
  for (const auto& [k, e] : storage_) out.push_back(k);
  return out;
}

std::string Blackboard::to_text(std::string_view key) const {
  auto entry = get_entry(key);
  if (!entry) return "";
  return entry->info.to_string(entry->value, enums());
}

}  // namespace c2f::bt
