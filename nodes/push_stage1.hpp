#pragma once
#include "nodes/push_skill.hpp"

namespace c2f::nodes {

/// Stage 1 (paper Fig. 5): goal-driven tactile push toward the target until the estimated object
/// centre is within `radius_mm` of the target position, or the push is carrying it past the
/// target (its distance grew `pass_margin_mm` beyond the closest seen: an object that turns
/// slowly cannot be steered into the radius, and stage 2 brings it onto the line from there), or,
/// with `stop_short_mm`, it has got as far along the target line as the stop-short point.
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
  double pass_margin_m_ = 0.002;
  double closest_m_ = 0;
  /// With stop_short_mm: the unit vector along the target line toward the full target.
  std::optional<Eigen::Vector2d> advance_dir_;
  double max_turn_rad_ = 0;
  /// The sensor's heading at the first reading in contact: where max_turn_deg is measured from.
  std::optional<double> first_heading_rad_;
};

}  // namespace c2f::nodes
