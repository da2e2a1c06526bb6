#pragma once
// `c2f experiment fine --friction-sweep`: the fine protocol at the four friction corners of
// issue 19 (object-table 0.065 and 0.6 x sensor 0.3 and 1.0), one run each, with a summary per
// object and corner: successes and mean absolute errors, checked against the issue's
// acceptance (>= 95 % success, mean |x|, |y| <= 3 mm, |theta| <= 2.5 deg).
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

#include "app/experiment/experiment.hpp"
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
/// Parses --friction "TABLE,SENSOR" (each > 0 and <= 2); throws ExperimentBadInput naming the option.
FrictionCorner parse_friction_argument(const std::string& text);

/// Whether one object's results at one corner meet the acceptance: successes >= 95 % of
/// `trials`, mean |x| and |y| <= 3 mm, mean |theta| <= 2.5 deg (when defined).
bool meets_friction_acceptance(int successes, int trials, double x_mm, double y_mm, std::optional<double> theta_deg);

/// Runs the sweep (each corner as run_experiment with --friction) and prints the summary, or
/// with --json {"corners": [{"table_friction", "sensor_friction", "run", "realism", "rows": [..
/// as run_experiment's rows, plus "trials" and "meets_acceptance"]}], "wall_time_s"}.
/// Throws ExperimentBadInput for bad input (as run_experiment, and --friction or --shard/--slurm
/// with the sweep).
int run_friction_sweep(const ExperimentOptions& options);

}  // namespace c2f::app::experiment
