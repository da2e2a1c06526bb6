#pragma once
// RunOnce(then_skip) (BT.CPP 4.x RunOnceNode).
#include <string>

#include "bt/decorator_node.hpp"

namespace c2f::bt {

/// Ticks the child until it completes once; afterwards returns SKIPPED (then_skip=true) or the
/// child's completed status, forever, without ticking it. halt() does not rewind it.
class RunOnceNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

  static PortsList provided_ports() {
    return {input_port<bool>("then_skip", true,
                             "If true, skip after the first execution, otherwise return the same NodeStatus returned "
                             "once by the child.")};
  }

  NodeStatus tick() override {
    const bool skip = try_get_input<bool>("then_skip").value_or(true);
    if (done_) return skip ? NodeStatus::kSkipped : result_;
    set_status(NodeStatus::kRunning);
    const NodeStatus s = child()->execute_tick();
    if (is_completed(s)) {
      done_ = true;
      result_ = s;
      reset_child();
    }
    return s;
  }

 private:
  bool done_ = false;
  NodeStatus result_ = NodeStatus::kIdle;
};

}  // namespace c2f::bt
