#pragma once
#include "nodes/push_skill.hpp"

namespace c2f::nodes {

/// The paper's baseline (Lloyd & Lepora's pusher alone): push toward the target, stopping when
/// the sensor (the dome's tip) is within `tolerance_mm` of the target position.
class SingleStagePush : public PushSkill {
 public:
  SingleStagePush(const std::string& name, const bt::NodeConfig& config, std::shared_ptr<SkillContext> context)
      : PushSkill(name, config, std::move(context), 0) {}
  static bt::PortsList provided_ports();

 protected:
  std::string begin() override;
  bool done(const Eigen::Vector2d& p_centre, const PushReading& reading) override;
  double bearing(const Eigen::Vector2d& p_centre, const PushReading& reading) override;

 private:
  double tolerance_m_ = 0.01;
};

}  // namespace c2f::nodes
