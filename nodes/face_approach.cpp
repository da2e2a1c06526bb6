#include "nodes/face_approach.hpp"

#include <fmt/format.h>

#include <cmath>

#include "geometry/units.hpp"

namespace c2f::nodes {

FaceApproach::FaceApproach(const control::PushPlan& plan, ApproachParams params)
    : plan_(plan), params_(params), motion_(plan.waypoints, params.travel_speed_m_s) {}

FaceApproach::State FaceApproach::update(robot::Robot& robot) {
  switch (phase_) {
    case Phase::kWaypoints: {
      // Descending to the push height the dome may touch what the plan did not keep clear of
      // (a neighbouring object): stop there rather than press on to a fault.
      if (motion_.final_move_started() && robot.is_moving() &&
          robot.end_effector_pose().z_m < plan_.waypoints.back().z_m + params_.watch_height_m &&
          perception::has_contact(robot.tactile_image(), params_.watch_threshold)) {
        robot.stop();
        failure_ = "touched an object on the way to the push pose (a neighbour in the path?); stopped";
        return State::kFailed;
      }
      const WaypointMotion::State s = motion_.update(robot);
      if (s == WaypointMotion::State::kRefused) {
        failure_ = "path to the push pose refused: " + motion_.refusal();
        return State::kFailed;
      }
      if (s == WaypointMotion::State::kMoving) return State::kMoving;
      approach_start_ = robot.end_effector_pose();
      // A straight move to the end of the approach budget, stopped at the first contact: every
      // backend has linear moves (the MG400 has no velocity mode). Near the edge of the
      // workspace the budget's end may be out of reach when the face is not: try shorter.
      robot::CommandResult r = robot::CommandResult::refused("no approach tried");
      for (double share : {1.0, 0.5, 0.25}) {
        geometry::Pose4 end = approach_start_;
        end.x_m += share * params_.max_approach_m * std::cos(plan_.heading_rad);
        end.y_m += share * params_.max_approach_m * std::sin(plan_.heading_rad);
        if ((r = robot.move_linear(end, params_.approach_speed_m_s))) break;
      }
      if (!r) {
        failure_ = "approach refused: " + r.reason;
        return State::kFailed;
      }
      phase_ = Phase::kApproach;
      return State::kMoving;
    }
    case Phase::kApproach: {
      if (perception::has_contact(robot.tactile_image(), params_.contact_threshold)) {
        robot.stop();
        phase_ = Phase::kStopping;
        return State::kMoving;
      }
      if (!robot.is_moving()) {
        const geometry::Pose4 p = robot.end_effector_pose();
        failure_ = fmt::format("no contact after approaching {:.0f} mm past the pre-contact pose",
                               geometry::m_to_mm(std::hypot(p.x_m - approach_start_.x_m, p.y_m - approach_start_.y_m)));
        return State::kFailed;
      }
      return State::kMoving;
    }
    case Phase::kStopping:
      if (robot.is_moving()) return State::kMoving;
      phase_ = Phase::kDone;
      return State::kInContact;
    case Phase::kDone: return State::kInContact;
  }
  return State::kFailed;
}

}  // namespace c2f::nodes
