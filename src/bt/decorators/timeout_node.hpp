#pragma once
// Timeout(msec) (BT.CPP 4.x TimeoutNode), on the tree's clock, checked on tick.
#include <string>

#include "bt/decorator_node.hpp"

namespace c2f::bt {

/// The first tick starts the timer. On each later tick, if at least msec have elapsed on the
/// tree clock and the child is RUNNING, the child is halted and the node returns FAILURE
/// (BT.CPP halts it from its timer thread at the deadline and fails on the next tick: the same
/// transitions, in the same order, when the clock advances between ticks). Otherwise the child
/// is ticked and its status returned; a completed child resets the timer. msec 0: no timeout.
class TimeoutNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

  static PortsList provided_ports() {
    return {input_port<unsigned>("msec", "After a certain amount of time, halt() the child if it is still running.")};
  }

  NodeStatus tick() override {
    const unsigned msec = get_input<unsigned>("msec");
    if (!started_) {
      started_ = true;
      start_s_ = now_s();
      set_status(NodeStatus::kRunning);
    } else if (msec > 0 && now_s() - start_s_ + 1e-9 >= msec / 1000.0 && child()->status() == NodeStatus::kRunning) {
      reset_child();
      started_ = false;
      return NodeStatus::kFailure;
    }
    const NodeStatus s = child()->execute_tick();
    if (is_completed(s)) {
      started_ = false;
      reset_child();
    }
    return s;
  }

  void halt() override {
    started_ = false;
    DecoratorNode::halt();
  }

 private:
  bool started_ = false;
  double start_s_ = 0.0;
};

}  // namespace c2f::bt
