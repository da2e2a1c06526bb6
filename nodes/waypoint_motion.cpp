#include "nodes/waypoint_motion.hpp"

namespace c2f::nodes {

WaypointMotion::State WaypointMotion::update(robot::Robot& robot) {
  if (!refusal_.empty()) return State::kRefused;
  if (started_ && robot.is_moving()) return State::kMoving;
  if (next_ >= waypoints_.size()) return State::kDone;
  const robot::CommandResult r = robot.move_linear(waypoints_[next_], speed_m_s_);
  if (!r) {
    refusal_ = r.reason;
    return State::kRefused;
  }
  ++next_;
  started_ = true;
  return State::kMoving;
}

}  // namespace c2f::nodes
