#pragma once
// Repeat(num_cycles) (BT.CPP 4.x RepeatNode).
#include <stdexcept>
#include <string>

#include "bt/decorator_node.hpp"

namespace c2f::bt {

/// Ticks the child again each time it succeeds, until it has succeeded num_cycles times (-1:
/// forever) -> SUCCESS; the count survives RUNNING ticks. A child that was IDLE before this
/// tick and succeeded within it, with cycles to go, makes it return RUNNING and request a
/// wake-up (BT.CPP: so the loop stays interruptible); a child that had been RUNNING and then
/// succeeds is ticked again within the same tick. FAILURE: count reset, FAILURE. SKIPPED:
/// child reset, SKIPPED, count kept. num_cycles 0: SUCCESS without ticking the child. halt()
/// resets the count.
class RepeatNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

  static PortsList provided_ports() {
    return {
        input_port<int>("num_cycles", "Repeat a successful child up to N times. Use -1 to create an infinite loop.")};
  }

  NodeStatus tick() override {
    const int num_cycles = get_input<int>("num_cycles");
    bool do_loop = count_ < num_cycles || num_cycles == -1;
    set_status(NodeStatus::kRunning);
    while (do_loop) {
      const NodeStatus previous = child()->status();
      const NodeStatus s = child()->execute_tick();
      switch (s) {
        case NodeStatus::kSuccess:
          ++count_;
          do_loop = count_ < num_cycles || num_cycles == -1;
          reset_child();
          if (requires_wake_up() && previous == NodeStatus::kIdle && do_loop) {
            emit_wake_up_signal();
            return NodeStatus::kRunning;
          }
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
