#pragma once
// The base of every skill: a StatefulActionNode that talks to the robot only through
// robot::Robot, stops the arm when halted, fails with a reason ("PushStage1: contact lost ...")
// that reaches the event sink and SkillContext::last_failure, and fails at once on a robot fault.
#include <memory>
#include <string>

#include "bt/action_node.hpp"
#include "nodes/pose_ports.hpp"
#include "nodes/skill_context.hpp"

namespace c2f::nodes {

class SkillNode : public bt::StatefulActionNode {
 public:
  SkillNode(const std::string& name, const bt::NodeConfig& config, std::shared_ptr<SkillContext> context);

  bt::NodeStatus on_start() final;
  bt::NodeStatus on_running() final;
  void on_halted() final;

 protected:
  /// The skill's first tick (ports are read here). Precondition: a robot is connected.
  virtual bt::NodeStatus start() = 0;
  /// Following ticks while RUNNING.
  virtual bt::NodeStatus running() = 0;
  /// Extra clean-up on halt (the arm has already been told to stop).
  virtual void halted() {}

  robot::Robot& robot() const { return *context_->robot; }
  SkillContext& context() const { return *context_; }
  /// Stops the arm, records "<Type>: <reason>" and returns FAILURE.
  bt::NodeStatus fail(const std::string& reason);
  /// Records the success (with optional details) and returns SUCCESS.
  bt::NodeStatus succeed(const std::string& details = {});
  void emit(const std::string& kind, const std::string& details) const;
  void emit_localisation(const std::string& kind, const geometry::Pose2& pose, double length_m, double width_m) const;
  /// Robot time (s).
  double time_s() const;

 private:
  bt::NodeStatus guarded(bool first);
  std::shared_ptr<SkillContext> context_;
};

}  // namespace c2f::nodes
