#include "nodes/vision_push.hpp"

#include <fmt/format.h>

#include <cmath>

#include "control/push_face.hpp"
#include "geometry/units.hpp"
#include "nodes/pose_ports.hpp"
#include "nodes/push_planning.hpp"

namespace c2f::nodes {

using geometry::m_to_mm;
using geometry::mm_to_m;

geometry::Pose4 blind_push_end(const geometry::Pose4& contact, double direction_rad, double distance_m) {
  geometry::Pose4 end = contact;
  end.x_m += distance_m * std::cos(direction_rad);
  end.y_m += distance_m * std::sin(direction_rad);
  return end;
}

bt::PortsList VisionPush::provided_ports() {
  return {bt::input_port<geometry::Pose2>("target", "Target object pose \"x;y;theta\" (mm, mm, deg), table frame"),
          bt::input_port<geometry::Pose2>("object_pose", "{object_pose}",
                                          "Last vision estimate of the object pose (mm, mm, deg)"),
          bt::input_port<ObjectSize>("object_size", "{object_size}", "Object size from vision \"l;w;h\" (mm)"),
          bt::input_port<double>("tolerance_mm", 1.0, "No push when the estimate is this close to the target (mm)"),
          bt::input_port<double>("push_height_mm", 20.0, "Height of the dome's centre above the table (mm)"),
          bt::input_port<double>("push_speed_mm_s", 50.0, "Speed of the push (mm/s)"),
          bt::input_port<double>("back_off_mm", 6.0, "Straight back-off after the push (mm)"),
          bt::input_port<int>("stage", 1, "Which push of the tree (1..3): the pictures colour its path by it")};
}

bt::NodeStatus VisionPush::start() {
  const geometry::Pose2 target = get_input<geometry::Pose2>("target");
  const geometry::Pose2 object = get_input<geometry::Pose2>("object_pose");
  const ObjectSize size = get_input<ObjectSize>("object_size");
  const double tolerance_mm = get_input<double>("tolerance_mm");
  if (!(tolerance_mm > 0)) return fail(fmt::format("tolerance_mm = {}: must be > 0", tolerance_mm));
  const double speed_mm_s = get_input<double>("push_speed_mm_s");
  if (!(speed_mm_s > 0 && speed_mm_s <= 300)) {
    return fail(fmt::format("push_speed_mm_s = {}: must be in (0, 300]", speed_mm_s));
  }
  push_speed_m_s_ = mm_to_m(speed_mm_s);
  const double back_off_mm = get_input<double>("back_off_mm");
  if (!(back_off_mm >= 0)) return fail(fmt::format("back_off_mm = {}: must be >= 0", back_off_mm));
  back_off_m_ = mm_to_m(back_off_mm);
  if (!control::is_valid(footprint(size))) return fail("object_size: not a valid outline");
  stage_ = get_input<int>("stage");
  if (stage_ < 1 || stage_ > 3) return fail(fmt::format("stage = {}: must be 1, 2 or 3", stage_));
  estimate_ = object;

  const robot::TactileCalibration calib = robot().tactile_calibration();
  const double reach = calib.p_FlangeDomeCentre_m.head<2>().norm() + calib.dome_radius_m + size.length_m / 2;
  if (const std::string w = context().workspace.check_target(target, reach); !w.empty()) return fail(w);

  const Eigen::Vector2d to_target = target.position() - object.position();
  distance_m_ = to_target.norm();
  if (distance_m_ <= mm_to_m(tolerance_mm)) {
    phase_ = Phase::kBackOff;  // nothing to do: running() succeeds once the arm is still
    motion_ = WaypointMotion();
    return running();
  }
  const double direction = std::atan2(to_target.y(), to_target.x());
  const control::PushPlanParams params =
      push_plan_params(calib, mm_to_m(get_input<double>("push_height_mm")), size.height_m);
  const ReachablePlan chosen = first_reachable_plan(robot().end_effector_pose(), object, footprint(size), {direction},
                                                    params, context().workspace);
  push_end_ = blind_push_end(chosen.plan.contact_pose, direction, distance_m_);
  if (!context().workspace.reaches(push_end_)) {
    return fail(fmt::format("the push's end ({:.0f}, {:.0f}) mm is out of the arm's reach", m_to_mm(push_end_.x_m),
                            m_to_mm(push_end_.y_m)));
  }
  motion_ = WaypointMotion(chosen.plan.waypoints, 0.2);  // rise, travel, descend to the pre-contact pose
  phase_ = Phase::kApproach;
  return running();
}

bt::NodeStatus VisionPush::running() {
  const WaypointMotion::State s = motion_.empty() ? WaypointMotion::State::kDone : motion_.update(robot());
  if (s == WaypointMotion::State::kRefused) return fail("move refused: " + motion_.refusal());
  if (phase_ == Phase::kPush && context().events != nullptr) {
    // The sensor's path while it pushes blind, with the vision estimate it pushes from.
    context().events->on_push_sample({time_s(), path(), stage_, robot().end_effector_pose(), estimate_, false, 0, 0});
  }
  if (s == WaypointMotion::State::kMoving) return bt::NodeStatus::kRunning;
  switch (phase_) {
    case Phase::kApproach:
      motion_ = WaypointMotion({push_end_}, push_speed_m_s_);
      phase_ = Phase::kPush;
      return running();
    case Phase::kPush: {
      const geometry::Pose4 ee = robot().end_effector_pose();
      const geometry::Pose4 back = blind_push_end(ee, ee.r_rad + geometry::kPi, back_off_m_);
      motion_ = WaypointMotion({back}, push_speed_m_s_);
      phase_ = Phase::kBackOff;
      return running();
    }
    case Phase::kBackOff: break;
  }
  if (robot().is_moving()) return bt::NodeStatus::kRunning;
  return succeed(distance_m_ > 0 && !motion_.empty()
                     ? fmt::format("pushed {:.1f} mm toward the target without touch feedback", m_to_mm(distance_m_))
                     : "already at the target (vision)");
}

}  // namespace c2f::nodes
