#pragma once
// Status transitions of tree nodes and the observers that receive them (loggers, the database).
#include <cstdint>
#include <string>

#include "bt/node_status.hpp"

namespace c2f::bt {

/// One status change of one node. `time_s` is the tree's clock (Clock::now_s) at the change;
/// `path` is the node's full path (see TreeNode::path); `type_id` its registered type.
struct Transition {
  double time_s = 0.0;
  std::uint16_t uid = 0;
  std::string path;
  std::string type_id;
  NodeStatus previous = NodeStatus::kIdle;
  NodeStatus current = NodeStatus::kIdle;
};

/// Receives every transition of every node of a tree, synchronously, in the order they happen,
/// transitions back to IDLE included. Must not tick or halt the tree from inside the callback.
class TransitionObserver {
 public:
  virtual ~TransitionObserver() = default;
  virtual void on_transition(const Transition& transition) = 0;
};

}  // namespace c2f::bt
