#pragma once
#include <vector>

#include "nodes/skill_node.hpp"
#include "nodes/waypoint_motion.hpp"
#include "perception/localisation.hpp"

namespace c2f::nodes {

/// Coarse reach (paper §III.B): move the camera above `look_from`, then close the loop on the
/// camera image: localise the object, move the camera above it, descend to the bottleneck height
/// (the object's top height is estimated from the apparent size change during the descent), and
/// repeat until the estimate moves less than `converge_mm`. Outputs the object's pose and size.
/// vision="geometric" localises with segmentation + minAreaRect (the learned models f/g are
/// selected with vision="learned" once models/coarse_*.yml exist).
class CoarseReach : public SkillNode {
 public:
  using SkillNode::SkillNode;
  static bt::PortsList provided_ports();

 protected:
  bt::NodeStatus start() override;
  bt::NodeStatus running() override;

 private:
  enum class Phase { kToLookFrom, kAboveHigh, kAboveLow, kRefine };
  bt::NodeStatus move_above(const Eigen::Vector2d& p, double z_m, Phase next);
  Phase phase_ = Phase::kToLookFrom;
  WaypointMotion motion_;
  double look_z_m_ = 0.25, bottleneck_z_m_ = 0.17, converge_m_ = 0.001, top_m_ = 0.05;
  std::vector<perception::ApparentSize> views_;
  std::optional<perception::ObjectObservation> last_;
  int iterations_ = 0;
};

}  // namespace c2f::nodes
