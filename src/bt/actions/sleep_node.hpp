#pragma once
// Sleep(msec) (BT.CPP 4.x SleepNode), a stateful action on the tree's clock.
#include <string>

#include "bt/action_node.hpp"

namespace c2f::bt {

/// msec 0: SUCCESS on the first tick. Otherwise RUNNING until msec have elapsed on the tree
/// clock since the first tick, then SUCCESS. Halting it stops the wait.
class SleepNode : public StatefulActionNode {
 public:
  using StatefulActionNode::StatefulActionNode;

  static PortsList provided_ports() { return {input_port<unsigned>("msec", "")}; }

  NodeStatus on_start() override {
    msec_ = get_input<unsigned>("msec");
    if (msec_ == 0) return NodeStatus::kSuccess;
    start_s_ = now_s();
    return NodeStatus::kRunning;
  }
  NodeStatus on_running() override {
    return now_s() - start_s_ + 1e-9 >= msec_ / 1000.0 ? NodeStatus::kSuccess : NodeStatus::kRunning;
  }
  void on_halted() override {}

 private:
  unsigned msec_ = 0;
  double start_s_ = 0.0;
};

}  // namespace c2f::bt
