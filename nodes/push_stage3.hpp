#pragma once
#include "nodes/face_approach.hpp"
#include "nodes/push_skill.hpp"

namespace c2f::nodes {

/// Stage 3 (paper Fig. 5): from the relocalised pose, move to the face opposite the target along
/// the target line and push along that line (translational) until the estimated centre reaches
/// the target within `tolerance_mm`.
class PushStage3 : public PushSkill {
 public:
  PushStage3(const std::string& name, const bt::NodeConfig& config, std::shared_ptr<SkillContext> context)
      : PushSkill(name, config, std::move(context), 3) {}
  static bt::PortsList provided_ports();

 protected:
  std::string begin() override;
  bool done(const Eigen::Vector2d& p_centre, const PushReading& reading) override;
  double bearing(const Eigen::Vector2d& p_centre, const PushReading& reading) override;
  double forward_limit(const Eigen::Vector2d& p_centre) override;

 private:
  double tolerance_m_ = 0.0005;
  double direction_rad_ = 0;
  double lookahead_m_ = 0.03;
};

}  // namespace c2f::nodes
