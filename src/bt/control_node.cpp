#include "bt/control_node.hpp"

namespace c2f::bt {

void ControlNode::halt() {
  reset_children();
  reset_status();
}

void ControlNode::halt_child(std::size_t index) {
  TreeNode* child = children_[index];
  if (child->status() == NodeStatus::kRunning) child->halt_node();
  child->reset_status();
}

void ControlNode::halt_children(std::size_t first) {
  for (std::size_t i = first; i < children_.size(); ++i) halt_child(i);
}

}  // namespace c2f::bt
