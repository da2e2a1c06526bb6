#pragma once
// Detects physics failures after a step: non-finite state, an object off the table, deep
// interpenetration. Returns a reason for the log, never throws or aborts.
#include <string>

#include "sim/world.hpp"

namespace c2f::sim {

struct PhysicsLimits {
  /// Deepest allowed penetration between objects, table and walls (metres).
  double max_penetration_m = 0.005;
  /// Deepest allowed indentation of the dome into an object (metres).
  double max_sensor_penetration_m = 0.012;
  /// Deepest allowed overlap of the end effector with a wall (metres).
  double max_sensor_wall_penetration_m = 0.002;
  /// Objects whose centre falls this far below the table have fallen off (metres).
  double fall_height_m = 0.02;
};

/// Empty if the world is healthy, otherwise the first failure found, e.g.
/// "object 'cuboid' left the table at (512.3, 10.0) mm".
std::string check_physics(const World& world, const PhysicsLimits& limits = {});

}  // namespace c2f::sim
