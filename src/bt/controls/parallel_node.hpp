#pragma once
// Parallel(success_count, failure_count) (BT.CPP 4.x ParallelNode).
#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>

#include "bt/control_node.hpp"

namespace c2f::bt {

/// Ticks every child not yet completed, in order, each tick. A negative threshold t means
/// children_count + t + 1 (so -1 = all). After each child it checks: successes >= success
/// threshold (with a negative success_count, skipped children count as successes) -> reset all
/// children, SUCCESS; failures == failure threshold, or too many failures to ever succeed ->
/// reset all children, FAILURE. Remaining children are then not ticked. Otherwise RUNNING, or
/// SKIPPED if every child skipped this tick. Throws std::logic_error when a threshold exceeds
/// the number of children.
class ParallelNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

  static PortsList provided_ports() {
    return {input_port<int>("success_count", -1, "number of children that need to succeed to trigger a SUCCESS"),
            input_port<int>("failure_count", 1, "number of children that need to fail to trigger a FAILURE")};
  }

  NodeStatus tick() override {
    success_threshold_ = get_input<int>("success_count");
    failure_threshold_ = get_input<int>("failure_count");
    const std::size_t n = children_count();
    const std::size_t required_success = threshold(success_threshold_);
    const std::size_t required_failure = threshold(failure_threshold_);
    if (n < required_success) throw std::logic_error(path() + ": fewer children than success_count");
    if (n < required_failure) throw std::logic_error(path() + ": fewer children than failure_count");
    set_status(NodeStatus::kRunning);
    std::size_t skipped = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (completed_.count(i) == 0) {
        const NodeStatus s = children()[i]->execute_tick();
        switch (s) {
          case NodeStatus::kSkipped: ++skipped; break;
          case NodeStatus::kSuccess:
            completed_.insert(i);
            ++success_count_;
            break;
          case NodeStatus::kFailure:
            completed_.insert(i);
            ++failure_count_;
            break;
          case NodeStatus::kRunning: break;
          case NodeStatus::kIdle: throw std::logic_error(path() + ": a child returned IDLE");
        }
      }
      if (success_count_ >= required_success ||
          (success_threshold_ < 0 && success_count_ + skipped >= required_success)) {
        clear();
        reset_children();
        return NodeStatus::kSuccess;
      }
      if (n - failure_count_ < required_success || failure_count_ == required_failure) {
        clear();
        reset_children();
        return NodeStatus::kFailure;
      }
    }
    return skipped == n ? NodeStatus::kSkipped : NodeStatus::kRunning;
  }

  void halt() override {
    clear();
    ControlNode::halt();
  }

 private:
  std::size_t threshold(int t) const {
    if (t < 0) return static_cast<std::size_t>(std::max(static_cast<int>(children_count()) + t + 1, 0));
    return static_cast<std::size_t>(t);
  }
  void clear() {
    completed_.clear();
    success_count_ = 0;
    failure_count_ = 0;
  }

  int success_threshold_ = -1;
  int failure_threshold_ = 1;
  std::set<std::size_t> completed_;
  std::size_t success_count_ = 0;
  std::size_t failure_count_ = 0;
};

}  // namespace c2f::bt
