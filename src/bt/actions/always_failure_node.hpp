#pragma once
// AlwaysFailure (BT.CPP 4.x AlwaysFailureNode).
#include <string>

#include "bt/action_node.hpp"

namespace c2f::bt {

class AlwaysFailureNode : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  NodeStatus tick() override { return NodeStatus::kFailure; }
};

}  // namespace c2f::bt
