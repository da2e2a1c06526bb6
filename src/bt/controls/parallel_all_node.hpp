#pragma once
// ParallelAll(max_failures) (BT.CPP 4.x ParallelAllNode).
#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>

#include "bt/control_node.hpp"

namespace c2f::bt {

/// Ticks every child not yet completed, each tick, until all have completed (or skipped).
/// Then halts/resets all children and returns FAILURE when at least max_failures failed
/// (negative: children_count + max_failures + 1), else SUCCESS. SKIPPED when every child
/// skipped this tick; otherwise RUNNING.
class ParallelAllNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

  static PortsList provided_ports() {
    return {input_port<int>("max_failures", 1,
                            "If the number of children returning FAILURE exceeds this value, ParallelAll returns "
                            "FAILURE")};
  }

  NodeStatus tick() override {
    const int max_failures = get_input<int>("max_failures");
    const std::size_t n = children_count();
    const std::size_t failure_threshold =
        max_failures < 0 ? static_cast<std::size_t>(std::max(static_cast<int>(n) + max_failures + 1, 0))
                         : static_cast<std::size_t>(max_failures);
    if (n < failure_threshold) throw std::logic_error(path() + ": fewer children than max_failures");
    set_status(NodeStatus::kRunning);
    std::size_t skipped = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (completed_.count(i) != 0) continue;
      const NodeStatus s = children()[i]->execute_tick();
      switch (s) {
        case NodeStatus::kSuccess: completed_.insert(i); break;
        case NodeStatus::kFailure:
          completed_.insert(i);
          ++failure_count_;
          break;
        case NodeStatus::kRunning: break;
        case NodeStatus::kSkipped: ++skipped; break;
        case NodeStatus::kIdle: throw std::logic_error(path() + ": a child returned IDLE");
      }
    }
    if (skipped == n) return NodeStatus::kSkipped;
    if (skipped + completed_.size() >= n) {
      halt_children();
      completed_.clear();
      const NodeStatus result = failure_count_ >= failure_threshold ? NodeStatus::kFailure : NodeStatus::kSuccess;
      failure_count_ = 0;
      return result;
    }
    return NodeStatus::kRunning;
  }

  void halt() override {
    completed_.clear();
    failure_count_ = 0;
    ControlNode::halt();
  }

 private:
  std::set<std::size_t> completed_;
  std::size_t failure_count_ = 0;
};

}  // namespace c2f::bt
