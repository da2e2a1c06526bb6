#pragma once
// Getting the sensor onto an object's face: the collision-free waypoints of a control::PushPlan
// (rise, travel, descend outside the object), then a slow approach along the heading until the
// tactile image shows contact.
#include <string>

#include "control/push_face.hpp"
#include "nodes/waypoint_motion.hpp"
#include "perception/tactile_estimator.hpp"
#include "robot/robot.hpp"

namespace c2f::nodes {

struct ApproachParams {
  double travel_speed_m_s = 0.15;
  double approach_speed_m_s = 0.01;
  /// Give up when no contact after this distance past the pre-contact pose.
  double max_approach_m = 0.03;
  /// Contact when the deepest tactile pixel reaches this level (0..255).
  int contact_threshold = perception::kDefaultContactThreshold;
  /// On the final descent to the push pose, watch for contact once the flange is this close
  /// above the push height (m).
  double watch_height_m = 0.03;
  /// ... at this level (0..255): above the contact threshold, which the realistic sensor's
  /// noise crosses now and then (0.4 mm).
  int watch_threshold = 20;
};

class FaceApproach {
 public:
  enum class State { kMoving, kInContact, kFailed };

  FaceApproach() = default;
  FaceApproach(const control::PushPlan& plan, ApproachParams params);

  /// Call once per tick. kFailed leaves the reason in failure().
  State update(robot::Robot& robot);
  const std::string& failure() const { return failure_; }

 private:
  enum class Phase { kWaypoints, kApproach, kStopping, kDone };
  control::PushPlan plan_;
  ApproachParams params_;
  WaypointMotion motion_;
  Phase phase_ = Phase::kWaypoints;
  geometry::Pose4 approach_start_;
  std::string failure_;
};

}  // namespace c2f::nodes
