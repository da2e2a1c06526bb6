#pragma once
// IfThenElse (BT.CPP 4.x IfThenElseNode): 2 or 3 children: condition, then, [else].
#include <stdexcept>
#include <string>

#include "bt/control_node.hpp"

namespace c2f::bt {

/// The condition (child 1) is ticked until it completes; SUCCESS selects child 2, FAILURE
/// child 3 (with 2 children: returns FAILURE at once, WITHOUT resetting the condition, as
/// BT.CPP). The selected branch is ticked until it completes; then all children are reset and
/// its status returned. Deviation: a SKIPPED condition makes the node return SKIPPED (BT.CPP
/// throws a logic error there).
class IfThenElseNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static constexpr std::size_t kMinChildren = 2;
  static constexpr std::size_t kMaxChildren = 3;

  NodeStatus tick() override {
    const std::size_t n = children_count();
    set_status(NodeStatus::kRunning);
    if (branch_ == 0) {
      const NodeStatus c = children()[0]->execute_tick();
      if (c == NodeStatus::kRunning) return c;
      if (c == NodeStatus::kSkipped) return c;
      if (c == NodeStatus::kSuccess) {
        branch_ = 1;
      } else if (c == NodeStatus::kFailure) {
        if (n == 3) {
          branch_ = 2;
        } else {
          return c;
        }
      }
    }
    const NodeStatus s = children()[branch_]->execute_tick();
    if (s == NodeStatus::kRunning) return s;
    reset_children();
    branch_ = 0;
    return s;
  }

  void halt() override {
    branch_ = 0;
    ControlNode::halt();
  }

 private:
  std::size_t branch_ = 0;
};

}  // namespace c2f::bt
