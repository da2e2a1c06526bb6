#pragma once
// SubTree (BT.CPP 4.x SubTreeNode): the root of an instantiated BehaviorTree, in its own
// blackboard scope (set up by the loader: port remapping and `_autoremap`).
#include <string>

#include "bt/decorator_node.hpp"

namespace c2f::bt {

class SubTreeNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  NodeKind kind() const override { return NodeKind::kSubTree; }

  static PortsList provided_ports() {
    return {input_port<bool>("_autoremap", false, "If true, all the ports with the same name will be remapped")};
  }

  /// The subtree's BehaviorTree ID.
  const std::string& subtree_id() const { return subtree_id_; }
  void set_subtree_id(std::string id) { subtree_id_ = std::move(id); }

  NodeStatus tick() override {
    if (status() == NodeStatus::kIdle) set_status(NodeStatus::kRunning);
    const NodeStatus s = child()->execute_tick();
    if (is_completed(s)) reset_child();
    return s;
  }

 private:
  std::string subtree_id_;
};

}  // namespace c2f::bt
