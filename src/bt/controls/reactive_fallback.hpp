#pragma once
// ReactiveFallback (BT.CPP 4.x): re-ticks every child from the first on every tick.
#include <stdexcept>
#include <string>

#include "bt/control_node.hpp"

namespace c2f::bt {

/// Each tick, children from the first: FAILURE -> next; SKIPPED -> reset that child, next;
/// RUNNING -> halt every OTHER child, return RUNNING; SUCCESS -> reset all children, SUCCESS.
/// All failed: reset all children, FAILURE (SKIPPED if every child skipped).
class ReactiveFallback : public ControlNode {
 public:
  using ControlNode::ControlNode;

  NodeStatus tick() override {
    bool all_skipped = true;
    set_status(NodeStatus::kRunning);
    for (std::size_t i = 0; i < children_count(); ++i) {
      const NodeStatus s = children()[i]->execute_tick();
      all_skipped = all_skipped && s == NodeStatus::kSkipped;
      switch (s) {
        case NodeStatus::kRunning:
          for (std::size_t j = 0; j < children_count(); ++j) {
            if (j != i) halt_child(j);
          }
          return NodeStatus::kRunning;
        case NodeStatus::kFailure: break;
        case NodeStatus::kSuccess: reset_children(); return NodeStatus::kSuccess;
        case NodeStatus::kSkipped: halt_child(i); break;
        case NodeStatus::kIdle: throw std::logic_error(path() + ": a child returned IDLE");
      }
    }
    reset_children();
    return all_skipped ? NodeStatus::kSkipped : NodeStatus::kFailure;
  }
};

}  // namespace c2f::bt
