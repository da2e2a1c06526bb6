#pragma once
#include "nodes/skill_node.hpp"
#include "nodes/waypoint_motion.hpp"

namespace c2f::nodes {

/// A straight end-effector move to `pose` ("x;y;z;r", mm and deg) at `speed_mm_s`.
class MoveTo : public SkillNode {
 public:
  using SkillNode::SkillNode;
  static bt::PortsList provided_ports();

 protected:
  bt::NodeStatus start() override;
  bt::NodeStatus running() override;

 private:
  WaypointMotion motion_;
};

/// Rises straight up to `height_mm` (end-effector z), keeping x, y and r.
class Retract : public SkillNode {
 public:
  using SkillNode::SkillNode;
  static bt::PortsList provided_ports();

 protected:
  bt::NodeStatus start() override;
  bt::NodeStatus running() override;

 private:
  WaypointMotion motion_;
};

}  // namespace c2f::nodes
