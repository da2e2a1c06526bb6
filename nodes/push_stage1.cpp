#include "nodes/push_stage1.hpp"

#include <fmt/format.h>

#include "control/target_alignment.hpp"
#include "control/termination.hpp"
#include "geometry/units.hpp"

namespace c2f::nodes {

bt::PortsList PushStage1::provided_ports() {
  bt::PortsList p = common_ports();
  p.insert(bt::input_port<double>("radius_mm", 30.0, "Stage 1 ends within this distance of the target (mm)"));
  p.insert(bt::input_port<double>("stop_short_mm", 0.0,
                                  "Aim this far before the target along its orientation line, leaving the rest to stage 3 (mm)"));
  return p;
}

std::string PushStage1::begin() {
  const double r_mm = get_input<double>("radius_mm");
  if (!(r_mm > 0)) return fmt::format("radius_mm = {}: must be > 0", r_mm);
  radius_m_ = geometry::mm_to_m(r_mm);
  const double short_mm = get_input<double>("stop_short_mm");
  if (!(short_mm >= 0)) return fmt::format("stop_short_mm = {}: must be >= 0", short_mm);
  if (short_mm > 0) {
    const auto object = try_get_input<geometry::Pose2>("object_pose");
    target_ = stop_short_of(target_, object ? object->position() : target_.position(), geometry::mm_to_m(short_mm));
  }
  return {};
}

bool PushStage1::done(const Eigen::Vector2d& c, const PushReading&) {
  return control::stage1_done(c, target_.position(), radius_m_);
}

double PushStage1::bearing(const Eigen::Vector2d&, const PushReading& r) {
  return control::bearing_to_point_rad(r.X_TableSensor, target_.position());
}

}  // namespace c2f::nodes
