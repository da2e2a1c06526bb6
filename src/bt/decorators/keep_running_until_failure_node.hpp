#pragma once
// KeepRunningUntilFailure (BT.CPP 4.x KeepRunningUntilFailureNode).
#include <string>

#include "bt/decorator_node.hpp"

namespace c2f::bt {

/// Child SUCCESS: child reset, RUNNING. FAILURE: child reset, FAILURE. RUNNING: RUNNING.
/// SKIPPED: this node's status unchanged (RUNNING after set_status), as BT.CPP's default case.
class KeepRunningUntilFailureNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

  NodeStatus tick() override {
    set_status(NodeStatus::kRunning);
    const NodeStatus s = child()->execute_tick();
    switch (s) {
      case NodeStatus::kFailure: reset_child(); return NodeStatus::kFailure;
      case NodeStatus::kSuccess: reset_child(); return NodeStatus::kRunning;
      case NodeStatus::kRunning: return NodeStatus::kRunning;
      default: break;
    }
    return status();
  }
};

}  // namespace c2f::bt
