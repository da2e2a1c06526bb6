#pragma once
// The vision-only baseline (issue 19): the control that shows what touch adds. From the last
// vision estimate of the object, one straight push toward the target, with no tactile reading:
// rise, travel and descend to the face the push meets (control::plan_push), then move the
// sensor straight along the direction from the estimated centre to the target by that distance,
// and back off. The tree looks again (Relocalise) between pushes; trees/vision_only.xml makes
// as many pushes as the multi-stage tree has pushing stages.
// Ports: target (Pose2), object_pose ("{object_pose}", vision), object_size ("{object_size}"),
// tolerance_mm, push_height_mm, push_speed_mm_s, back_off_mm, stage (which of the tree's pushes:
// the pictures colour the sensor's path by it; each tick of the push is a sample, not in contact).
#include <Eigen/Core>
#include <string>

#include "nodes/skill_node.hpp"
#include "nodes/waypoint_motion.hpp"

namespace c2f::nodes {

/// The end-effector pose at the end of a blind push: `contact` (the dome's tip touching the
/// face the vision estimate puts there) moved by `distance_m` along `direction_rad` (table
/// frame), at the same height and wrist angle. Pure.
geometry::Pose4 blind_push_end(const geometry::Pose4& contact, double direction_rad, double distance_m);

class VisionPush : public SkillNode {
 public:
  using SkillNode::SkillNode;
  static bt::PortsList provided_ports();

 protected:
  bt::NodeStatus start() override;
  bt::NodeStatus running() override;

 private:
  enum class Phase { kApproach, kPush, kBackOff };
  Phase phase_ = Phase::kApproach;
  WaypointMotion motion_;
  geometry::Pose4 push_end_;
  double push_speed_m_s_ = 0.05;
  double back_off_m_ = 0.006;
  double distance_m_ = 0;
  int stage_ = 1;
  geometry::Pose2 estimate_;
};

}  // namespace c2f::nodes
