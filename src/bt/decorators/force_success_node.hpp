#pragma once
// ForceSuccess (BT.CPP 4.x ForceSuccessNode).
#include <string>

#include "bt/decorator_node.hpp"

namespace c2f::bt {

/// A completed child (reset first) gives SUCCESS; RUNNING and SKIPPED pass through.
class ForceSuccessNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

  NodeStatus tick() override {
    set_status(NodeStatus::kRunning);
    const NodeStatus s = child()->execute_tick();
    if (is_completed(s)) {
      reset_child();
      return NodeStatus::kSuccess;
    }
    return s;
  }
};

}  // namespace c2f::bt
