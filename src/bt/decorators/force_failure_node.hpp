#pragma once
// ForceFailure (BT.CPP 4.x ForceFailureNode).
#include <string>

#include "bt/decorator_node.hpp"

namespace c2f::bt {

/// A completed child (reset first) gives FAILURE; RUNNING and SKIPPED pass through.
class ForceFailureNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

  NodeStatus tick() override {
    set_status(NodeStatus::kRunning);
    const NodeStatus s = child()->execute_tick();
    if (is_completed(s)) {
      reset_child();
      return NodeStatus::kFailure;
    }
    return s;
  }
};

}  // namespace c2f::bt
