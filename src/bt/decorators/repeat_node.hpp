#pragma once
// Repeat(num_cycles) (BT.CPP 4.x RepeatNode).
#include <stdexcept>
#include <string>

#include "bt/decorator_node.hpp"

namespace c2f::bt {

/// Ticks the child again, within the same tick, each time it succeeds, until it has
/// succeeded num_cycles times (-1: forever) -> SUCCESS; the count survives RUNNING ticks.
/// FAILURE: count reset, FAILURE. SKIPPED: child reset, SKIPPED, count kept. num_cycles 0:
/// SUCCESS without ticking the child. halt() resets the count.
class RepeatNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

  static PortsList provided_ports() {
    return {input_port<int>("num_cycles", "Repeat a successful child up to N times. Use -1 to create an infinite loop.")};
  }

  NodeStatus tick() override {
    const int num_cycles = get_input<int>("num_cycles");
    bool do_loop = count_ < num_cycles || num_cycles == -1;
    set_status(NodeStatus::kRunning);
    while (do_loop) {
      const NodeStatus s = child()->execute_tick();
      switch (s) {
        case NodeStatus::kSuccess:
          ++count_;
          do_loop = count_ < num_cycles || num_cycles == -1;
          reset_child();
          break;
        case NodeStatus::kFailure:
          count_ = 0;
          reset_child();
          return NodeStatus::kFailure;
        case NodeStatus::kRunning: return NodeStatus::kRunning;
        case NodeStatus::kSkipped: reset_child(); return NodeStatus::kSkipped;
        case NodeStatus::kIdle: throw std::logic_error(path() + ": the child returned IDLE");
      }
    }
    count_ = 0;
    return NodeStatus::kSuccess;
  }

  void halt() override {
    count_ = 0;
    DecoratorNode::halt();
  }

 private:
  int count_ = 0;
};

}  // namespace c2f::bt
