#include "nodes/skill_node.hpp"

#include <fmt/format.h>

#include <exception>

namespace c2f::nodes {

SkillNode::SkillNode(const std::string& name, const bt::NodeConfig& config, std::shared_ptr<SkillContext> context)
    : bt::StatefulActionNode(name, config), context_(std::move(context)) {}

double SkillNode::time_s() const { return context_->robot != nullptr ? context_->robot->now_s() : 0.0; }

void SkillNode::emit(const std::string& kind, const std::string& details) const {
  if (context_->events == nullptr) return;
  context_->events->on_skill_event({time_s(), path(), type_id(), kind, details});
}

void SkillNode::emit_localisation(const std::string& kind, const geometry::Pose2& pose, double length_m,
                                  double width_m) const {
  if (context_->events == nullptr) return;
  context_->events->on_localisation({time_s(), path(), kind, pose, length_m, width_m});
}

bt::NodeStatus SkillNode::fail(const std::string& reason) {
  if (context_->robot != nullptr) context_->robot->stop();
  context_->last_failure = fmt::format("{}: {}", type_id(), reason);
  emit("failure", reason);
  return bt::NodeStatus::kFailure;
}

bt::NodeStatus SkillNode::succeed(const std::string& details) {
  emit("success", details);
  return bt::NodeStatus::kSuccess;
}

bt::NodeStatus SkillNode::guarded(bool first) {
  if (context_->robot == nullptr) return fail("no robot backend (run with --backend sim or mg400)");
  if (const std::string f = context_->robot->fault(); !f.empty()) return fail("robot fault: " + f);
  try {
    return first ? start() : running();
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}

bt::NodeStatus SkillNode::on_start() {
  emit("start", {});
  return guarded(true);
}

bt::NodeStatus SkillNode::on_running() { return guarded(false); }

void SkillNode::on_halted() {
  if (context_->robot != nullptr) context_->robot->stop();
  halted();
  emit("halted", {});
}

}  // namespace c2f::nodes
