#pragma once
// AlwaysSuccess (BT.CPP 4.x AlwaysSuccessNode).
#include <string>

#include "bt/action_node.hpp"

namespace c2f::bt {

class AlwaysSuccessNode : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  NodeStatus tick() override { return NodeStatus::kSuccess; }
};

}  // namespace c2f::bt
