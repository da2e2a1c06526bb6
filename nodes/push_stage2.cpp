#include "nodes/push_stage2.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "control/target_alignment.hpp"
#include "control/termination.hpp"
#include "geometry/units.hpp"

namespace c2f::nodes {

bt::PortsList PushStage2::provided_ports() {
  bt::PortsList p = common_ports();
  p.insert(bt::input_port<double>("tolerance_mm", 1.0, "Stage 2 ends within this distance of the target line (mm)"));
  return p;
}

std::string PushStage2::begin() {
  const double t_mm = get_input<double>("tolerance_mm");
  if (!(t_mm > 0)) return fmt::format("tolerance_mm = {}: must be > 0", t_mm);
  tolerance_m_ = geometry::mm_to_m(t_mm);
  direction_rad_.reset();
  previous_distance_m_.reset();
  return {};
}

bool PushStage2::done(const Eigen::Vector2d& c, const PushReading&) {
  const double d = control::signed_distance_to_target_line(c, target_);
  if (!direction_rad_) direction_rad_ = control::stage2_push_direction_rad(c, target_);
  const bool finished = control::stage2_done(previous_distance_m_.value_or(d), d, tolerance_m_);
  previous_distance_m_ = d;
  return finished;
}

double PushStage2::bearing(const Eigen::Vector2d& c, const PushReading& r) {
  if (!direction_rad_) direction_rad_ = control::stage2_push_direction_rad(c, target_);
  return control::bearing_of_direction_rad(r.X_TableSensor, *direction_rad_);
}

double PushStage2::forward_limit(const Eigen::Vector2d& c) {
  // The forward step's share across the line: slow down near the line so it is not overshot.
  const double d = std::abs(control::signed_distance_to_target_line(c, target_));
  return std::max(0.0005, std::min(pusher().params().forward_step_m, d));
}

}  // namespace c2f::nodes
