#pragma once
#include "nodes/face_approach.hpp"
#include "nodes/skill_node.hpp"

namespace c2f::nodes {

/// The initial push pose (paper §III.B, Fig. 2(c)): the face on the side away from the target
/// along the axis where the target is farther, the sensor square to it at push height, reached
/// by rise-travel-descend outside the object, then a slow approach until the tactile image shows
/// contact. Outputs the push pose (end effector, "x;y;z;r").
class InitialPushPose : public SkillNode {
 public:
  using SkillNode::SkillNode;
  static bt::PortsList provided_ports();

 protected:
  bt::NodeStatus start() override;
  bt::NodeStatus running() override;

 private:
  FaceApproach approach_;
};

}  // namespace c2f::nodes
