#include "nodes/push_stage2.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "control/target_alignment.hpp"
#include "control/termination.hpp"
#include "geometry/angles.hpp"
#include "geometry/units.hpp"
#include "nodes/push_planning.hpp"

namespace c2f::nodes {

bt::PortsList PushStage2::provided_ports() {
  bt::PortsList p = common_ports();
  p.insert(bt::input_port<double>("tolerance_mm", 1.0, "Stage 2 ends within this distance of the target line (mm)"));
  p.insert(bt::input_port<double>(
      "stop_short_mm", 0.0,
      "Aim this far before the target along its orientation line, leaving the rest to stage 3 (mm)"));
  p.insert(bt::input_port<geometry::Pose2>(
      "start_estimate", "{object_estimate}",
      "Where the object is: the previous push's estimate, or a Relocalise's pose (mm, deg)"));
  p.insert(
      bt::input_port<double>("skip_within_mm", 0.0,
                             "Leave the object alone when its start estimate is already this close to the target line "
                             "(stage 3's pursuit takes out the rest; 0: always push) (mm)"));
  p.insert(bt::input_port<std::string>(
      "push_side", "any",
      "The side of the target line stage 2 may push from: any | left | right (left: +90 deg from the "
      "target orientation); an object on the other side is left alone (a neighbour there leaves no "
      "room for the sensor)"));
  p.insert(bt::input_port<double>("reapproach_deg", 30.0,
                                  "Re-approach the face opposite the line when the push must turn more than this, or "
                                  "the sensor is off the object (deg)"));
  return p;
}

std::string PushStage2::begin() {
  const double t_mm = get_input<double>("tolerance_mm");
  if (!(t_mm > 0)) return fmt::format("tolerance_mm = {}: must be > 0", t_mm);
  tolerance_m_ = geometry::mm_to_m(t_mm);
  direction_rad_.reset();
  const double skip_mm = get_input<double>("skip_within_mm");
  if (!(skip_mm >= 0)) return fmt::format("skip_within_mm = {}: must be >= 0", skip_mm);
  const std::string side = get_input<std::string>("push_side");
  if (side != "any" && side != "left" && side != "right") {
    return fmt::format("push_side = \"{}\": must be any, left or right", side);
  }
  if (const auto estimate = try_get_input<geometry::Pose2>("start_estimate")) {
    const double off_line_m = control::signed_distance_to_target_line(estimate->position(), target_);
    const bool other_side = (side == "left" && off_line_m < 0) || (side == "right" && off_line_m > 0);
    if (std::abs(off_line_m) < geometry::mm_to_m(skip_mm) || other_side) {
      finish_without_pushing(estimate->position());
      return {};
    }
    const double heading = robot().end_effector_pose().r_rad;
    direction_rad_ = control::stage2_push_direction_rad(estimate->position(), target_, size_.faces);
    const double turn = std::abs(geometry::wrap_angle(*direction_rad_ - heading));
    // At push height, the estimate comes from the push that got here: the pushed face is square
    // to the heading (its normal is the heading's opposite). Raised (after a Relocalise), the
    // estimate is a vision pose and its orientation a face normal. Proprioception decides, not a
    // tactile image, so the sensor's noise sequence is the same either way.
    const double push_flange_z_m = push_height_m_ - robot().tactile_calibration().p_FlangeDomeCentre_m.z();
    const bool touching = std::abs(robot().end_effector_pose().z_m - push_flange_z_m) < 0.01;
    const geometry::Pose2 object =
        touching ? geometry::Pose2{estimate->x_m, estimate->y_m, geometry::wrap_angle(heading + geometry::kPi)}
                 : *estimate;
    if (!touching || turn > geometry::deg_to_rad(get_input<double>("reapproach_deg"))) {
      // The best direction whose push poses the arm reaches (a hexagon at the target's x can be
      // pushed from either side; one of them may be past the arm's outer reach).
      const ReachablePlan chosen =
          first_reachable_plan(robot().end_effector_pose(), object, footprint(size_),
                               control::stage2_push_directions_rad(estimate->position(), target_, size_.faces),
                               plan_params(), context().workspace);
      direction_rad_ = chosen.direction_rad;
      start_approach(chosen.plan);
      set_pushed_face(object, *direction_rad_);
    } else {
      continue_from_centre(estimate->position());
    }
  }
  const double short_mm = get_input<double>("stop_short_mm");
  if (!(short_mm >= 0)) return fmt::format("stop_short_mm = {}: must be >= 0", short_mm);
  if (short_mm > 0) {
    const auto object = try_get_input<geometry::Pose2>("object_pose");
    target_ = stop_short_of(target_, object ? object->position() : target_.position(), geometry::mm_to_m(short_mm));
  }
  return {};
}

bool PushStage2::done(const Eigen::Vector2d& c, const PushReading&) {
  if (!direction_rad_) direction_rad_ = control::stage2_push_direction_rad(c, target_, size_.faces);
  return control::stage2_done(c, target_, *direction_rad_, tolerance_m_);
}

double PushStage2::bearing(const Eigen::Vector2d& c, const PushReading& r) {
  if (!direction_rad_) direction_rad_ = control::stage2_push_direction_rad(c, target_, size_.faces);
  return control::bearing_of_direction_rad(r.X_TableSensor, *direction_rad_);
}

double PushStage2::forward_limit(const Eigen::Vector2d& c) {
  // Slow down near the line so it is not overshot.
  const double to_go = control::remaining_to_target_line(c, target_, direction_rad_.value_or(0.0));
  return std::max(0.0005, std::min(pusher().params().forward_step_m, to_go));
}

}  // namespace c2f::nodes
