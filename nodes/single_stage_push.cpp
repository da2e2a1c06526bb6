#include "nodes/single_stage_push.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "control/target_alignment.hpp"
#include "control/termination.hpp"
#include "geometry/units.hpp"

namespace c2f::nodes {

bt::PortsList SingleStagePush::provided_ports() {
  bt::PortsList p = common_ports();
  p.insert(bt::input_port<double>("tolerance_mm", 2.0,
                                  "Stop when the estimated object centre is this close to the target position (mm)"));
  return p;
}

std::string SingleStagePush::begin() {
  const double t_mm = get_input<double>("tolerance_mm");
  if (!(t_mm > 0)) return fmt::format("tolerance_mm = {}: must be > 0", t_mm);
  tolerance_m_ = geometry::mm_to_m(t_mm);
  closest_m_ = std::numeric_limits<double>::infinity();
  return {};
}

bool SingleStagePush::done(const Eigen::Vector2d& c, const PushReading&) {
  const double distance_m = (c - target_.position()).norm();
  if (control::stage1_passing_target(distance_m, closest_m_, 0.002)) return true;
  closest_m_ = std::min(closest_m_, distance_m);
  return control::single_stage_done(c, target_.position(), tolerance_m_);
}

double SingleStagePush::bearing(const Eigen::Vector2d&, const PushReading& r) {
  return control::bearing_to_point_rad(r.X_TableSensor, target_.position());
}

}  // namespace c2f::nodes
