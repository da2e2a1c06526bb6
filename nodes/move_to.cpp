#include "nodes/move_to.hpp"

#include <fmt/format.h>

#include <functional>

#include "geometry/units.hpp"

namespace c2f::nodes {

namespace {
bt::NodeStatus follow(WaypointMotion& motion, robot::Robot& robot, SkillNode& node,
                      const std::function<bt::NodeStatus(const std::string&)>& fail) {
  (void)node;
  switch (motion.update(robot)) {
    case WaypointMotion::State::kMoving: return bt::NodeStatus::kRunning;
    case WaypointMotion::State::kDone: return bt::NodeStatus::kSuccess;
    case WaypointMotion::State::kRefused: break;
  }
  return fail("move refused: " + motion.refusal());
}
}  // namespace

bt::PortsList MoveTo::provided_ports() {
  return {bt::input_port<geometry::Pose4>("pose", "End-effector target \"x;y;z;r\" (mm, mm, mm, deg)"),
          bt::input_port<double>("speed_mm_s", 150.0, "Cruise speed (mm/s)")};
}

bt::NodeStatus MoveTo::start() {
  const double v = get_input<double>("speed_mm_s");
  if (!(v > 0)) return fail(fmt::format("speed_mm_s = {}: must be > 0", v));
  motion_ = WaypointMotion({get_input<geometry::Pose4>("pose")}, geometry::mm_to_m(v));
  return running();
}

bt::NodeStatus MoveTo::running() {
  const bt::NodeStatus s = follow(motion_, robot(), *this, [this](const std::string& w) { return fail(w); });
  return s == bt::NodeStatus::kSuccess ? succeed() : s;
}

bt::PortsList Retract::provided_ports() {
  return {bt::input_port<double>("height_mm", 200.0, "End-effector height to rise to (mm)"),
          bt::input_port<double>("speed_mm_s", 150.0, "Cruise speed (mm/s)")};
}

bt::NodeStatus Retract::start() {
  const double v = get_input<double>("speed_mm_s");
  if (!(v > 0)) return fail(fmt::format("speed_mm_s = {}: must be > 0", v));
  geometry::Pose4 p = robot().end_effector_pose();
  p.z_m = geometry::mm_to_m(get_input<double>("height_mm"));
  motion_ = WaypointMotion({p}, geometry::mm_to_m(v));
  return running();
}

bt::NodeStatus Retract::running() {
  const bt::NodeStatus s = follow(motion_, robot(), *this, [this](const std::string& w) { return fail(w); });
  return s == bt::NodeStatus::kSuccess ? succeed() : s;
}

}  // namespace c2f::nodes
