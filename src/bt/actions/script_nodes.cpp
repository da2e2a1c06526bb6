#include "bt/actions/script_condition.hpp"
#include "bt/actions/script_node.hpp"
#include "bt/blackboard_environment.hpp"

namespace c2f::bt {

ScriptNode::ScriptNode(const std::string& name, const NodeConfig& config)
    : SyncActionNode(name, config), program_(script::Program::compile(get_input<std::string>("code"))) {}

NodeStatus ScriptNode::tick() {
  BlackboardEnvironment env(blackboard());
  program_.evaluate(env);
  return NodeStatus::kSuccess;
}

ScriptCondition::ScriptCondition(const std::string& name, const NodeConfig& config)
    : ConditionNode(name, config), program_(script::Program::compile(get_input<std::string>("code"))) {}

NodeStatus ScriptCondition::tick() {
  BlackboardEnvironment env(blackboard());
  return script::truthy(program_.evaluate(env)) ? NodeStatus::kSuccess : NodeStatus::kFailure;
}

}  // namespace c2f::bt
