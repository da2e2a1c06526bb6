#pragma once
#include "nodes/push_skill.hpp"

namespace c2f::nodes {

/// Stage 1 (paper Fig. 5): goal-driven tactile push toward the target until the estimated object
/// centre is within `radius_mm` of the target position.
class PushStage1 : public PushSkill {
 public:
  PushStage1(const std::string& name, const bt::NodeConfig& config, std::shared_ptr<SkillContext> context)
      : PushSkill(name, config, std::move(context), 1) {}
  static bt::PortsList provided_ports();

 protected:
  std::string begin() override;
  bool done(const Eigen::Vector2d& p_centre, const PushReading& reading) override;
  double bearing(const Eigen::Vector2d& p_centre, const PushReading& reading) override;

 private:
  double radius_m_ = 0.03;
};

}  // namespace c2f::nodes
