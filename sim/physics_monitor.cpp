#include "sim/physics_monitor.hpp"

#include <fmt/format.h>

#include <cmath>

#include "geometry/units.hpp"

namespace c2f::sim {

using geometry::m_to_mm;

std::string check_physics(const World& world, const PhysicsLimits& limits) {
  const TableSpec& t = world.table();
  for (std::size_t i = 0; i < world.object_count(); ++i) {
    // A sleeping object's state is the one that passed the check after an earlier step.
    if (world.object_unchanged_by_last_step(i)) continue;
    const Eigen::Isometry3d X = world.object_isometry(i);
    const Eigen::Vector3d p = X.translation();
    const Eigen::Vector3d v = world.object_linear_velocity(i);
    const Eigen::Vector3d w = world.object_angular_velocity(i);
    if (!X.matrix().allFinite() || !v.allFinite() || !w.allFinite())
      return fmt::format("physics diverged: object '{}' has a non-finite state at t = {:.3f} s", world.object_name(i),
                         world.time_s());
    if (p.x() < t.x_min_m || p.x() > t.x_max_m || p.y() < t.y_min_m || p.y() > t.y_max_m ||
        p.z() < -limits.fall_height_m)
      return fmt::format("object '{}' left the table at ({:.1f}, {:.1f}, {:.1f}) mm", world.object_name(i),
                         m_to_mm(p.x()), m_to_mm(p.y()), m_to_mm(p.z()));
    if (v.norm() > 10 || w.norm() > 200)
      return fmt::format("physics diverged: object '{}' moves at {:.1f} m/s, {:.1f} rad/s", world.object_name(i),
                         v.norm(), w.norm());
  }
  const ContactStats& s = world.contact_stats();
  if (s.max_penetration_m > limits.max_penetration_m)
    return fmt::format("deep interpenetration of {} ({:.1f} mm > {:.1f} mm)", s.deepest_pair(),
                       m_to_mm(s.max_penetration_m), m_to_mm(limits.max_penetration_m));
  if (s.max_sensor_penetration_m > limits.max_sensor_penetration_m)
    return fmt::format("the tactile dome is pressed {:.1f} mm into an object (limit {:.1f} mm)",
                       m_to_mm(s.max_sensor_penetration_m), m_to_mm(limits.max_sensor_penetration_m));
  if (s.max_sensor_wall_penetration_m > limits.max_sensor_wall_penetration_m)
    return fmt::format("the end effector hit a wall ({:.1f} mm deep)", m_to_mm(s.max_sensor_wall_penetration_m));
  return {};
}

}  // namespace c2f::sim
