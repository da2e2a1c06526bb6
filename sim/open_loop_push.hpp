#pragma once
// An open-loop straight push, for checking the physics by hand (c2f scene --push) and in tests.
#include <string>

#include "sim/sim_robot.hpp"

namespace c2f::sim {

struct StraightPush {
  /// Start of the dome's centre in the table frame (metres), at the scene's push height.
  double x_m = 0, y_m = 0;
  /// Heading of the sensor (x_S) in the table frame.
  double heading_rad = 0;
  /// Distance the dome moves forward along its heading.
  double distance_m = 0.1;
  double speed_m_s = 0.02;
  /// Time to let the world settle after the push.
  double settle_s = 0.5;
};

struct PushOutcome {
  bool ok = true;
  std::string reason;       ///< refusal or physics fault
  double peak_force_n = 0;  ///< largest horizontal force on the sensor
  double mean_force_n = 0;  ///< mean horizontal force while in contact
};

/// The flange pose that puts the dome's centre at (x, y, push height) facing `heading_rad`.
geometry::Pose4 flange_for_dome(const Scene& scene, double x_m, double y_m, double heading_rad);

/// Teleports the end effector to the start, pushes along the heading, then settles.
PushOutcome run_straight_push(SimRobot& robot, const StraightPush& push);

}  // namespace c2f::sim
