#pragma once
// WhileDoElse (BT.CPP 4.x WhileDoElseNode): 2 or 3 children: condition, do, [else].
#include <stdexcept>
#include <string>

#include "bt/control_node.hpp"

namespace c2f::bt {

/// Reactive: the condition is ticked on every tick. RUNNING -> RUNNING. SUCCESS -> halt the
/// else branch (if any), tick "do". FAILURE -> halt "do", tick "else" (with 2 children:
/// FAILURE). A completed branch resets all children and returns its status. Deviation: a
/// SKIPPED condition resets the children and returns SKIPPED (BT.CPP returns IDLE to its
/// parent, which then throws).
class WhileDoElseNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static constexpr std::size_t kMinChildren = 2;
  static constexpr std::size_t kMaxChildren = 3;

  NodeStatus tick() override {
    const std::size_t n = children_count();
    set_status(NodeStatus::kRunning);
    const NodeStatus c = children()[0]->execute_tick();
    if (c == NodeStatus::kRunning) return c;
    NodeStatus s = NodeStatus::kSkipped;
    if (c == NodeStatus::kSuccess) {
      if (n == 3) halt_child(2);
      s = children()[1]->execute_tick();
    } else if (c == NodeStatus::kFailure) {
      if (n == 3) {
        halt_child(1);
        s = children()[2]->execute_tick();
      } else {
        s = NodeStatus::kFailure;
      }
    }
    if (s == NodeStatus::kRunning) return s;
    reset_children();
    return s;
  }
};

}  // namespace c2f::bt
