#include "nodes/push_stage1.hpp"

#include <fmt/format.h>

#include "control/target_alignment.hpp"
#include "control/termination.hpp"
#include "geometry/units.hpp"

namespace c2f::nodes {

bt::PortsList PushStage1::provided_ports() {
  bt::PortsList p = common_ports();
  p.insert(bt::input_port<double>("radius_mm", 30.0, "Stage 1 ends within this distance of the target (mm)"));
  return p;
}

std::string PushStage1::begin() {
  const double r_mm = get_input<double>("radius_mm");
  if (!(r_mm > 0)) return fmt::format("radius_mm = {}: must be > 0", r_mm);
  radius_m_ = geometry::mm_to_m(r_mm);
  return {};
}

bool PushStage1::done(const Eigen::Vector2d& c, const PushReading&) {
  return control::stage1_done(c, target_.position(), radius_m_);
}

double PushStage1::bearing(const Eigen::Vector2d&, const PushReading& r) {
  return control::bearing_to_point_rad(r.X_TableSensor, target_.position());
}

}  // namespace c2f::nodes
