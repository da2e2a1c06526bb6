#include "nodes/push_stage1.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "control/target_alignment.hpp"
#include "control/termination.hpp"
#include "geometry/angles.hpp"
#include "geometry/units.hpp"

namespace c2f::nodes {

bt::PortsList PushStage1::provided_ports() {
  bt::PortsList p = common_ports();
  p.insert(bt::input_port<double>("radius_mm", 30.0, "Stage 1 ends within this distance of the target (mm)"));
  p.insert(bt::input_port<double>(
      "pass_margin_mm", 2.0,
      "Stage 1 also ends once the object's distance to the target grows this much past the closest (mm)"));
  p.insert(bt::input_port<double>(
      "max_turn_deg", 180.0,
      "A polygonal object's push turns at most this far from its first heading (deg); round objects are not limited"));
  p.insert(bt::input_port<double>(
      "stop_short_mm", 0.0,
      "Aim this far before the target along its orientation line, leaving the rest to stage 3 (mm)"));
  return p;
}

std::string PushStage1::begin() {
  const double r_mm = get_input<double>("radius_mm");
  if (!(r_mm > 0)) return fmt::format("radius_mm = {}: must be > 0", r_mm);
  radius_m_ = geometry::mm_to_m(r_mm);
  const double margin_mm = get_input<double>("pass_margin_mm");
  if (!(margin_mm > 0)) return fmt::format("pass_margin_mm = {}: must be > 0", margin_mm);
  pass_margin_m_ = geometry::mm_to_m(margin_mm);
  closest_m_ = std::numeric_limits<double>::infinity();
  const double short_mm = get_input<double>("stop_short_mm");
  if (!(short_mm >= 0)) return fmt::format("stop_short_mm = {}: must be >= 0", short_mm);
  advance_dir_.reset();
  first_heading_rad_.reset();
  const double turn_deg = get_input<double>("max_turn_deg");
  if (!(turn_deg > 0 && turn_deg <= 180)) return fmt::format("max_turn_deg = {}: must be in (0, 180]", turn_deg);
  max_turn_rad_ = geometry::deg_to_rad(turn_deg);
  if (short_mm > 0) {
    const auto object = try_get_input<geometry::Pose2>("object_pose");
    const geometry::Pose2 full = target_;
    target_ = stop_short_of(target_, object ? object->position() : target_.position(), geometry::mm_to_m(short_mm));
    advance_dir_ = (full.position() - target_.position()).normalized();
  }
  return {};
}

bool PushStage1::done(const Eigen::Vector2d& c, const PushReading&) {
  const double distance_m = (c - target_.position()).norm();
  if (control::stage1_passing_target(distance_m, closest_m_, pass_margin_m_)) return true;
  // Past the stop-short point along the target line: going on would use up stage 3's stretch.
  if (advance_dir_ && advance_dir_->dot(c - target_.position()) >= 0) return true;
  closest_m_ = std::min(closest_m_, distance_m);
  return control::stage1_done(c, target_.position(), radius_m_);
}

double PushStage1::bearing(const Eigen::Vector2d&, const PushReading& r) {
  const double b = control::bearing_to_point_rad(r.X_TableSensor, target_.position());
  if (size_.faces == 0) return b;
  if (!first_heading_rad_) first_heading_rad_ = r.X_TableSensor.theta_rad;
  return control::bearing_within_turn_rad(r.X_TableSensor.theta_rad, b, *first_heading_rad_, max_turn_rad_);
}

}  // namespace c2f::nodes
