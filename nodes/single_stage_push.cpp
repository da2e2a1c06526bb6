#include "nodes/single_stage_push.hpp"

#include <fmt/format.h>

#include <cmath>

#include "control/target_alignment.hpp"
#include "control/termination.hpp"
#include "geometry/units.hpp"

namespace c2f::nodes {

bt::PortsList SingleStagePush::provided_ports() {
  bt::PortsList p = common_ports();
  p.insert(bt::input_port<double>("tolerance_mm", 10.0,
                                  "Stop when the end effector is this close to the target position (mm)"));
  return p;
}

std::string SingleStagePush::begin() {
  const double t_mm = get_input<double>("tolerance_mm");
  if (!(t_mm > 0)) return fmt::format("tolerance_mm = {}: must be > 0", t_mm);
  tolerance_m_ = geometry::mm_to_m(t_mm);
  return {};
}

bool SingleStagePush::done(const Eigen::Vector2d&, const PushReading& r) {
  // The pusher's end effector is the tactile dome: its tip, where it meets the object.
  const double radius = robot().tactile_calibration().dome_radius_m;
  const Eigen::Vector2d tip = r.X_TableSensor.position() +
                              radius * Eigen::Vector2d{std::cos(r.X_TableSensor.theta_rad), std::sin(r.X_TableSensor.theta_rad)};
  return control::single_stage_done(tip, target_.position(), tolerance_m_);
}

double SingleStagePush::bearing(const Eigen::Vector2d&, const PushReading& r) {
  return control::bearing_to_point_rad(r.X_TableSensor, target_.position());
}

}  // namespace c2f::nodes
