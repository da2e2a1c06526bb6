#include "bt/action_node.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace c2f::bt {

NodeStatus SyncActionNode::execute_tick() {
  const NodeStatus s = TreeNode::execute_tick();
  if (s == NodeStatus::kRunning) {
    throw std::logic_error(fmt::format("node '{}': a synchronous action must not return RUNNING", path()));
  }
  return s;
}

NodeStatus StatefulActionNode::tick() {
  const NodeStatus previous = status();
  if (previous == NodeStatus::kIdle) {
    halt_requested_ = false;
    const NodeStatus s = on_start();
    if (s == NodeStatus::kIdle) throw std::logic_error(fmt::format("node '{}': on_start() returned IDLE", path()));
    return s;
  }
  if (previous == NodeStatus::kRunning) {
    const NodeStatus s = on_running();
    if (s == NodeStatus::kIdle) throw std::logic_error(fmt::format("node '{}': on_running() returned IDLE", path()));
    return s;
  }
  return previous;
}

void StatefulActionNode::halt() {
  halt_requested_ = true;
  if (status() == NodeStatus::kRunning) on_halted();
  reset_status();
}

}  // namespace c2f::bt
