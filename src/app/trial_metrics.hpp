#pragma once
// Ground-truth metrics of a simulated trial (the harness only, never the skills): final pose
// errors against the target, orientation modulo the object's symmetry, and whether the object's
// footprint lies fully inside a box of the scene.
#include <optional>
#include <string>
#include <vector>

#include "geometry/angles.hpp"
#include "geometry/pose.hpp"
#include "sim/catalogue.hpp"
#include "sim/scene.hpp"

namespace c2f::app {

/// The inner rectangle of an open box, in the table frame: centre pose and half sizes (m).
struct BoxInterior {
  std::string name;
  geometry::Pose2 pose;
  double half_x_m = 0, half_y_m = 0;
};

/// Boxes recovered from the scene's walls named "<box>_px", "_nx", "_py", "_ny" (and the split
/// "_a"/"_b" stubs of an opening), as sim/scene.cpp builds them.
std::vector<BoxInterior> box_interiors(const std::vector<sim::Wall>& walls);

/// The rotational symmetry used for errors: a square box has a quarter turn (sim's catalogue
/// says a half turn for every box), regular N-gons 2 pi / N, round objects none.
geometry::SymmetryPeriod metric_symmetry(const sim::ObjectSpec& spec);

/// True when the whole footprint of `spec` at `pose` is inside `box` (a round object: its circle).
bool footprint_inside(const sim::ObjectSpec& spec, const geometry::Pose2& pose, const BoxInterior& box);

struct ObjectMetrics {
  std::string name;
  geometry::Pose2 final_pose;
  std::optional<geometry::Pose2> target;
  std::optional<double> err_x_m, err_y_m;
  std::optional<double> err_theta_rad;  ///< modulo symmetry; nullopt for round objects or no target
  std::optional<bool> inside_box;       ///< nullopt when the scene has no box
};

ObjectMetrics object_metrics(const std::string& name, const sim::ObjectSpec& spec, const geometry::Pose2& final_pose,
                             const std::optional<geometry::Pose2>& target, const std::vector<BoxInterior>& boxes);

}  // namespace c2f::app
