#include "bt/actions/script_condition.hpp"
#include "bt/actions/script_node.hpp"

namespace c2f::bt {

ScriptNode::ScriptNode(const std::string& name, const NodeConfig& config)
    : SyncActionNode(name, config),
      script_(script::Program::compile(get_input<std::string>("code")), this->config().blackboard) {}

NodeStatus ScriptNode::tick() {
  script_.evaluate();
  return NodeStatus::kSuccess;
}

ScriptCondition::ScriptCondition(const std::string& name, const NodeConfig& config)
    : ConditionNode(name, config),
      script_(script::Program::compile(get_input<std::string>("code")), this->config().blackboard) {}

NodeStatus ScriptCondition::tick() {
  return script::truthy(script_.evaluate()) ? NodeStatus::kSuccess : NodeStatus::kFailure;
}

}  // namespace c2f::bt
