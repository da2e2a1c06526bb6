#include "nodes/push_stage3.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "control/target_alignment.hpp"
#include "geometry/angles.hpp"
#include "control/termination.hpp"
#include "geometry/units.hpp"

namespace c2f::nodes {

bt::PortsList PushStage3::provided_ports() {
  bt::PortsList p = common_ports();
  p.insert(bt::input_port<double>("tolerance_mm", 0.5, "Stage 3 ends this close to the target along the line (mm)"));
  p.insert(bt::input_port<double>("push_height_mm", 20.0, "Height of the dome's centre above the table (mm)"));
  return p;
}

std::string PushStage3::begin() {
  const double t_mm = get_input<double>("tolerance_mm");
  if (!(t_mm > 0)) return fmt::format("tolerance_mm = {}: must be > 0", t_mm);
  tolerance_m_ = geometry::mm_to_m(t_mm);
  const geometry::Pose2 object = get_input<geometry::Pose2>("object_pose");
  const Eigen::Vector2d u{std::cos(target_.theta_rad), std::sin(target_.theta_rad)};
  direction_rad_ = u.dot(target_.position() - object.position()) >= 0 ? target_.theta_rad
                                                                       : geometry::wrap_angle(target_.theta_rad + geometry::kPi);
  const robot::TactileCalibration calib = robot().tactile_calibration();
  control::PushPlanParams params;
  params.sensor_height_m = geometry::mm_to_m(get_input<double>("push_height_mm"));
  params.safe_height_m = std::max(0.15, size_.height_m + 0.1);
  params.dome_radius_m = calib.dome_radius_m;
  params.p_FlangeSensor_m = calib.p_FlangeDomeCentre_m;
  const control::PushPlan plan =
      control::plan_push(robot().end_effector_pose(), object, {size_.length_m, size_.width_m}, direction_rad_, params);
  approach_ = FaceApproach(plan, {});
  in_contact_ = false;
  set_half_extent_m(face_half_extent_m(size_, object, direction_rad_));
  return {};
}

std::optional<bt::NodeStatus> PushStage3::approach() {
  if (in_contact_) return std::nullopt;
  const FaceApproach::State s = approach_.update(robot());
  if (s == FaceApproach::State::kFailed) return fail(approach_.failure());
  if (s == FaceApproach::State::kMoving) return bt::NodeStatus::kRunning;
  in_contact_ = true;
  pusher().reset();
  return std::nullopt;
}

bool PushStage3::done(const Eigen::Vector2d& c, const PushReading&) {
  return control::stage3_done(c, target_.position(), direction_rad_, tolerance_m_);
}

double PushStage3::bearing(const Eigen::Vector2d& c, const PushReading& r) {
  // Aim along the target line: at the point a little beyond the target on it, so the bearing
  // stays defined as the sensor approaches the target.
  (void)c;
  const Eigen::Vector2d u{std::cos(direction_rad_), std::sin(direction_rad_)};
  return control::bearing_to_point_rad(r.X_TableSensor, target_.position() + 0.1 * u);
}

double PushStage3::forward_limit(const Eigen::Vector2d& c) {
  const double remaining = control::remaining_along_push_line(c, target_.position(), direction_rad_);
  return std::clamp(remaining, 0.0, pusher().params().forward_step_m);
}

}  // namespace c2f::nodes
