#pragma once
// ReactiveSequence (BT.CPP 4.x): re-ticks every child from the first on every tick.
#include <stdexcept>
#include <string>

#include "bt/control_node.hpp"

namespace c2f::bt {

/// Each tick, children from the first: SUCCESS -> next; SKIPPED -> reset that child, next;
/// RUNNING -> halt every OTHER child (earlier ones are reset to IDLE, a later RUNNING one is
/// halted), return RUNNING; FAILURE -> reset all children (halting RUNNING ones), FAILURE.
/// All done: reset all children, SUCCESS (SKIPPED if every child skipped).
class ReactiveSequence : public ControlNode {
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
        case NodeStatus::kFailure: reset_children(); return NodeStatus::kFailure;
        case NodeStatus::kSuccess: break;
        case NodeStatus::kSkipped: halt_child(i); break;
        case NodeStatus::kIdle: throw std::logic_error(path() + ": a child returned IDLE");
      }
    }
    reset_children();
    return all_skipped ? NodeStatus::kSkipped : NodeStatus::kSuccess;
  }
};

}  // namespace c2f::bt
