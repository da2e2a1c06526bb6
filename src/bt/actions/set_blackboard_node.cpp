#include "bt/actions/set_blackboard_node.hpp"

#include <fmt/format.h>

namespace c2f::bt {

NodeStatus SetBlackboardNode::tick() {
  const std::string output_key = get_input<std::string>("output_key");
  const PortBinding& value = config().ports.at("value");
  try {
    if (value.is_key) {
      auto src = blackboard().get_entry(value.key);
      if (!src || !src->value.has_value()) return NodeStatus::kFailure;
      auto dst = blackboard().get_entry(output_key);
      if (!dst) dst = blackboard().declare(output_key, src->info);
      if (dst == src) return NodeStatus::kSuccess;
      if (dst->info.is_any() || dst->info.type() == src->value.type()) {
        if (dst->info.is_any() && !src->info.is_any()) dst->info = src->info;
        dst->value = src->value;
        ++dst->sequence_id;
      } else {
        const TypeInfo from = src->info.is_any() ? TypeInfo::of<std::string>() : src->info;
        auto converted = detail::convert_any(src->value, from, dst->info, blackboard().enums());
        if (!converted) {
          throw BlackboardError(
              fmt::format("cannot copy a {} into entry '{}' of type {}", from.name(), output_key, dst->info.name()));
        }
        dst->value = std::move(*converted);
        ++dst->sequence_id;
      }
    } else {
      blackboard().set_from_string(output_key, value.text);
    }
  } catch (const PortError&) {
    throw;
  } catch (const std::exception& e) {
    throw PortError(fmt::format("node '{}' port 'output_key': {}", path(), e.what()));
  }
  return NodeStatus::kSuccess;
}

}  // namespace c2f::bt
