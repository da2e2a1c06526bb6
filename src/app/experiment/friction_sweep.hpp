#pragma once
// `c2f experiment fine --friction-sweep`: the fine protocol at the four friction corners of
// issue 19 (object-table 0.065 and 0.6 x sensor 0.3 and 1.0), one run each, with a summary per
// object and corner: successes and mean absolute errors, checked against the issue's
// acceptance (>= 95 % success, mean |x|, |y| <= 3 mm, |theta| <= 2.5 deg).

#include "app/experiment/experiment.hpp"
#include "app/experiment/friction_corner.hpp"

namespace c2f::app::experiment {

/// Runs the sweep (each corner as run_experiment with --friction) and prints the summary, or
/// with --json {"corners": [{"table_friction", "sensor_friction", "run", "realism", "rows": [..
/// as run_experiment's rows, plus "trials" and "meets_acceptance"]}], "wall_time_s"}.
/// Throws ExperimentBadInput for bad input (as run_experiment, and --friction or --shard/--slurm
/// with the sweep).
int run_friction_sweep(const ExperimentOptions& options);

}  // namespace c2f::app::experiment
