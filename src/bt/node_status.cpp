#include "bt/node_status.hpp"

#include <string>

namespace c2f::bt {

std::string_view to_string(NodeStatus status) {
  switch (status) {
    case NodeStatus::kIdle: return "IDLE";
    case NodeStatus::kRunning: return "RUNNING";
    case NodeStatus::kSuccess: return "SUCCESS";
    case NodeStatus::kFailure: return "FAILURE";
    case NodeStatus::kSkipped: return "SKIPPED";
  }
  return "UNKNOWN";
}

std::optional<NodeStatus> parse_node_status(std::string_view text) {
  for (NodeStatus s :
       {NodeStatus::kIdle, NodeStatus::kRunning, NodeStatus::kSuccess, NodeStatus::kFailure, NodeStatus::kSkipped}) {
    if (to_string(s) == text) return s;
  }
  return std::nullopt;
}

NodeStatus StringConverter<NodeStatus>::parse(std::string_view text) {
  if (const auto s = parse_node_status(text)) return *s;
  throw ConversionError("expected IDLE, RUNNING, SUCCESS, FAILURE or SKIPPED, got '" + std::string(text) + "'");
}

}  // namespace c2f::bt
