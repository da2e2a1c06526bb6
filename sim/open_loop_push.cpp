#include "sim/open_loop_push.hpp"

#include <cmath>

namespace c2f::sim {

geometry::Pose4 flange_for_dome(const Scene& scene, double x_m, double y_m, double heading_rad) {
  const Eigen::Vector3d& off = scene.tactile.p_FlangeDomeCentre_m;
  const double c = std::cos(heading_rad), s = std::sin(heading_rad);
  return {x_m - (c * off.x() - s * off.y()), y_m - (s * off.x() + c * off.y()), scene.arm.push_height_m - off.z(),
          heading_rad};
}

PushOutcome run_straight_push(SimRobot& robot, const StraightPush& push) {
  PushOutcome out;
  const Scene& scene = robot.scene();
  const geometry::Pose4 start = flange_for_dome(scene, push.x_m, push.y_m, push.heading_rad);
  const geometry::Pose4 end =
      flange_for_dome(scene, push.x_m + push.distance_m * std::cos(push.heading_rad),
                      push.y_m + push.distance_m * std::sin(push.heading_rad), push.heading_rad);
  if (auto r = robot.reset_end_effector(start); !r) return {false, "start: " + r.reason, 0, 0};
  if (auto r = robot.move_linear(end, push.speed_m_s); !r) return {false, r.reason, 0, 0};
  double force_sum = 0;
  long in_contact = 0;
  while (robot.is_moving() && robot.fault().empty()) {
    robot.step();
    const Eigen::Vector3d f = robot.world().contact_stats().sensor_force_n;
    const double horizontal = std::hypot(f.x(), f.y());
    out.peak_force_n = std::max(out.peak_force_n, horizontal);
    if (robot.world().contact_stats().sensor_contacts > 0) {
      force_sum += horizontal;
      ++in_contact;
    }
  }
  robot.advance(push.settle_s);
  out.mean_force_n = in_contact > 0 ? force_sum / double(in_contact) : 0.0;
  if (!robot.fault().empty()) {
    out.ok = false;
    out.reason = robot.fault();
  }
  return out;
}

}  // namespace c2f::sim
