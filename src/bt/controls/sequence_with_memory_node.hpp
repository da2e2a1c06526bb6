#pragma once
// SequenceWithMemory (BT.CPP 4.x): a Sequence that does not restart from the first child after
// a FAILURE or a halt.
#include <stdexcept>
#include <string>

#include "bt/control_node.hpp"

namespace c2f::bt {

/// As Sequence, except: on FAILURE it halts/resets the children from the failed one on and
/// KEEPS its index, so the next tick retries the failed child; halt() keeps the index too
/// (BT.CPP leaves `current_child_idx_ = 0` commented out there). The index goes back to 0 only
/// when the last child completes. As BT.CPP (unlike Sequence, without an async flag): a child
/// that was IDLE and succeeded within this tick, with more children to go, makes it return
/// RUNNING and request a wake-up, so each synchronous child takes one tick_once().
class SequenceWithMemoryNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

  NodeStatus tick() override {
    const std::size_t n = children_count();
    if (!is_active(status())) skipped_count_ = 0;
    set_status(NodeStatus::kRunning);
    while (current_ < n) {
      TreeNode* child = children()[current_];
      const NodeStatus previous = child->status();
      const NodeStatus s = child->execute_tick();
      switch (s) {
        case NodeStatus::kRunning: return NodeStatus::kRunning;
        case NodeStatus::kFailure: halt_children(current_); return NodeStatus::kFailure;
        case NodeStatus::kSuccess:
          ++current_;
          if (requires_wake_up() && previous == NodeStatus::kIdle && current_ < n) {
            emit_wake_up_signal();
            return NodeStatus::kRunning;
          }
          break;
        case NodeStatus::kSkipped:
          ++current_;
          ++skipped_count_;
          break;
        case NodeStatus::kIdle: throw std::logic_error(path() + ": a child returned IDLE");
      }
    }
    const bool all_skipped = skipped_count_ == n;
    reset_children();
    current_ = 0;
    skipped_count_ = 0;
    return all_skipped ? NodeStatus::kSkipped : NodeStatus::kSuccess;
  }

  /// The index this node resumes at (for tests).
  std::size_t current_index() const { return current_; }

 private:
  std::size_t current_ = 0;
  std::size_t skipped_count_ = 0;
};

}  // namespace c2f::bt
