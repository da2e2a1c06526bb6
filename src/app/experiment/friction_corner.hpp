#pragma once
// The friction corners of issue 19 as plain data: (object-table, sensor) friction, how a corner
// is put into a scene, the text of --friction, and the acceptance a corner's results are
// checked against. Pure functions (friction_sweep.hpp runs the corners).
//
// A corner is set the way a scene author would set it: the scene's <Table friction> and
// <Tactile friction>, and every catalogue object's friction. The simulator combines an
// object's and the table's friction as sqrt(mu_object mu_table) (sim/world.cpp), so both are
// set to the corner's object-table value; the protocol's <Randomisation> (x0.9-1.1) and the
// realistic profile's friction field still vary it about that value.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/scene.hpp"

namespace c2f::app::experiment {

/// (object-table, sensor) friction.
using FrictionCorner = std::pair<double, double>;

/// The four corners: (0.065, 0.3), (0.065, 1.0), (0.6, 0.3), (0.6, 1.0).
const std::vector<FrictionCorner>& friction_corners();

/// Sets the corner in `scene`: table and every catalogue object at `corner.first`, the tactile
/// dome at `corner.second`.
void set_friction_corner(sim::Scene& scene, const FrictionCorner& corner);

/// "0.065,0.3": the text of --friction.
std::string friction_argument(const FrictionCorner& corner);
/// Parses --friction "TABLE,SENSOR" (each > 0 and <= 2); throws std::invalid_argument naming the option.
FrictionCorner parse_friction_argument(const std::string& text);

/// Whether one object's results at one corner meet the acceptance: successes >= 95 % of
/// `trials`, mean |x| and |y| <= 3 mm, mean |theta| <= 2.5 deg (when defined).
bool meets_friction_acceptance(int successes, int trials, double x_mm, double y_mm, std::optional<double> theta_deg);

}  // namespace c2f::app::experiment
