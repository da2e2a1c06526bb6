#pragma once
// The status a behaviour-tree node reports (BehaviorTree.CPP 4.x NodeStatus).
#include <optional>
#include <string>
#include <string_view>

#include "bt/string_converter.hpp"

namespace c2f::bt {

/// IDLE: not started or reset. RUNNING: ticked and not finished. SUCCESS / FAILURE: finished.
/// SKIPPED: returned by a tick whose precondition (`_skipIf`, `_while`) skipped the node; a node
/// never *keeps* SKIPPED as its status (it stays IDLE), it only reports it to its parent.
enum class NodeStatus { kIdle, kRunning, kSuccess, kFailure, kSkipped };

/// "IDLE", "RUNNING", "SUCCESS", "FAILURE", "SKIPPED".
std::string_view to_string(NodeStatus status);

/// Parses the names above (exact, upper case). nullopt for anything else.
std::optional<NodeStatus> parse_node_status(std::string_view text);

/// SUCCESS or FAILURE.
constexpr bool is_completed(NodeStatus s) { return s == NodeStatus::kSuccess || s == NodeStatus::kFailure; }

/// Neither IDLE nor SKIPPED.
constexpr bool is_active(NodeStatus s) { return s != NodeStatus::kIdle && s != NodeStatus::kSkipped; }

/// A port type (Precondition `else`, Loop `if_empty`): the names above; ConversionError else.
template <>
struct StringConverter<NodeStatus> {
  static NodeStatus parse(std::string_view text);
  static std::string to_string(NodeStatus value) { return std::string(bt::to_string(value)); }
  static std::string type_name() { return "NodeStatus"; }
};

}  // namespace c2f::bt
