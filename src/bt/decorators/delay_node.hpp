#pragma once
// Delay(delay_msec) (BT.CPP 4.x DelayNode), on the tree's clock, checked on tick.
#include <string>

#include "bt/decorator_node.hpp"

namespace c2f::bt {

/// The first tick starts the delay and returns RUNNING without ticking the child (also for
/// delay_msec 0, as BT.CPP's timer never fires within that same tick). Later ticks return
/// RUNNING until delay_msec have elapsed on the tree clock, then tick the child; a completed
/// child ends the delay (the next tick starts a new one).
class DelayNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

  static PortsList provided_ports() {
    return {input_port<unsigned>("delay_msec", "Tick the child after a few milliseconds")};
  }

  NodeStatus tick() override {
    const unsigned msec = get_input<unsigned>("delay_msec");
    if (!started_) {
      started_ = true;
      start_s_ = now_s();
      set_status(NodeStatus::kRunning);
      return NodeStatus::kRunning;
    }
    if (now_s() - start_s_ + 1e-9 < msec / 1000.0) return NodeStatus::kRunning;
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
