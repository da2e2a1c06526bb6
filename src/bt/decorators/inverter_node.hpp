#pragma once
// Inverter (BT.CPP 4.x InverterNode).
#include <stdexcept>
#include <string>

#include "bt/decorator_node.hpp"

namespace c2f::bt {

/// SUCCESS <-> FAILURE (the child is reset first); RUNNING and SKIPPED pass through.
class InverterNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

  NodeStatus tick() override {
    set_status(NodeStatus::kRunning);
    const NodeStatus s = child()->execute_tick();
    switch (s) {
      case NodeStatus::kSuccess: reset_child(); return NodeStatus::kFailure;
      case NodeStatus::kFailure: reset_child(); return NodeStatus::kSuccess;
      case NodeStatus::kRunning:
      case NodeStatus::kSkipped: return s;
      case NodeStatus::kIdle: break;
    }
    throw std::logic_error(path() + ": the child returned IDLE");
  }
};

}  // namespace c2f::bt
