#pragma once
#include "nodes/push_skill.hpp"

namespace c2f::nodes {

/// Stage 2 (paper Fig. 5): direction-driven push with the reference bearing fixed across the
/// target line, square to one of the object's faces at the target orientation
/// (control::stage2_push_direction_rad), until the estimated centre reaches the line through the
/// target along its orientation (within `tolerance_mm` along the push, or past it).
class PushStage2 : public PushSkill {
 public:
  PushStage2(const std::string& name, const bt::NodeConfig& config, std::shared_ptr<SkillContext> context)
      : PushSkill(name, config, std::move(context), 2) {}
  static bt::PortsList provided_ports();

 protected:
  std::string begin() override;
  bool done(const Eigen::Vector2d& p_centre, const PushReading& reading) override;
  double bearing(const Eigen::Vector2d& p_centre, const PushReading& reading) override;
  double forward_limit(const Eigen::Vector2d& p_centre) override;

 private:
  double tolerance_m_ = 0.001;
  std::optional<double> direction_rad_;
};

}  // namespace c2f::nodes
