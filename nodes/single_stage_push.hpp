#pragma once
#include "nodes/push_skill.hpp"

namespace c2f::nodes {

/// The paper's baseline (Lloyd & Lepora's pusher alone): push toward the target, stopping when
/// the estimated object centre is within `tolerance_mm` of the target position, or once it is
/// carried past it (its distance grew 2 mm beyond the closest). Stopping on the dome's tip, as
/// first built, left the object at least its half width past the target and ran 44 of 90 trials
/// off the MG400's reach: no baseline worth comparing against.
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
  double tolerance_m_ = 0.002;
  double closest_m_ = 0;
};

}  // namespace c2f::nodes
