#pragma once
// SetBlackboard(value, output_key) (BT.CPP 4.x SetBlackboardNode).
#include <string>

#include "bt/action_node.hpp"

namespace c2f::bt {

/// Writes `value` into the entry NAMED by `output_key` (a plain key name such as "answer", or
/// "{k}" to take the name from entry k). `value` is a literal text, or "{src}" to copy entry
/// src with its type. A text written to a typed entry is converted to that type (BlackboardError
/// -> PortError if it does not convert). FAILURE when the source entry is empty.
class SetBlackboardNode : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;

  static PortsList provided_ports() {
    PortsList ports;
    PortInfo value;
    value.description = "Value to be written into the output_key";
    ports.emplace("value", value);
    PortInfo key;
    key.direction = PortDirection::kInOut;
    key.description = "Name of the blackboard entry where the value should be written";
    ports.emplace("output_key", key);
    return ports;
  }

  NodeStatus tick() override;
};

}  // namespace c2f::bt
