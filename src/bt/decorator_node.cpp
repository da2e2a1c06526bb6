#include "bt/decorator_node.hpp"

namespace c2f::bt {

NodeStatus DecoratorNode::execute_tick() {
  const NodeStatus s = TreeNode::execute_tick();
  if (child_ != nullptr && is_completed(child_->status())) child_->reset_status();
  return s;
}

void DecoratorNode::halt() {
  reset_child();
  reset_status();
}

void DecoratorNode::reset_child() {
  if (child_ == nullptr) return;
  if (child_->status() == NodeStatus::kRunning) child_->halt_node();
  child_->reset_status();
}

}  // namespace c2f::bt
