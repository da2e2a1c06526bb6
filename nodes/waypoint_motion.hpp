#pragma once
// A sequence of straight end-effector moves, one started whenever the previous has finished.
#include <string>
#include <vector>

#include "geometry/pose.hpp"
#include "robot/robot.hpp"

namespace c2f::nodes {

class WaypointMotion {
 public:
  enum class State { kMoving, kDone, kRefused };

  WaypointMotion() = default;
  WaypointMotion(std::vector<geometry::Pose4> waypoints, double speed_m_s)
      : waypoints_(std::move(waypoints)), speed_m_s_(speed_m_s) {}

  /// Call once per tick: starts the next move when the arm is still. kRefused leaves the reason
  /// in refusal().
  State update(robot::Robot& robot);
  const std::string& refusal() const { return refusal_; }
  bool empty() const { return waypoints_.empty(); }
  /// Whether the last waypoint's move has been commanded.
  bool final_move_started() const { return started_ && next_ == waypoints_.size(); }

 private:
  std::vector<geometry::Pose4> waypoints_;
  double speed_m_s_ = 0.1;
  std::size_t next_ = 0;
  bool started_ = false;
  std::string refusal_;
};

}  // namespace c2f::nodes
