#pragma once
// `c2f experiment coarse|fine`: the paper's protocols (§IV.A) run in simulation, logged to the
// trial database as one run, summarised with the database's Table II / III functions and printed
// beside the paper's numbers (paper_reference.hpp).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace c2f::app::experiment {

enum class Protocol { kCoarse, kFine };

struct ExperimentOptions {
  Protocol protocol = Protocol::kFine;
  std::vector<std::string> objects;                     ///< empty: the paper's simulated set
  int trials = -1;                                      ///< per object (and method); -1: 10 (coarse) or 30 (fine)
  std::vector<std::string> methods{"single", "multi"};  ///< fine only
  std::uint64_t seed = 1;
  int jobs = 1;
  std::string scene_file;        ///< empty: sim/scenes/push_single.xml
  std::string tree_file;         ///< fine, multi-stage tree; empty: trees/push_to_pose.xml
  std::string single_tree_file;  ///< fine, single-stage tree; empty: trees/single_stage.xml
  std::string vision_tree_file;  ///< fine, vision-only tree; empty: trees/vision_only.xml (methods.hpp)
  /// --friction TABLE,SENSOR: the object-table and sensor friction of every trial
  /// (friction_sweep.hpp); nullopt: the scene's and the catalogue's.
  std::optional<std::pair<double, double>> friction;
  bool friction_sweep = false;    ///< --friction-sweep: the four corners, one run each
  std::string tactile;            ///< "", "geometric" or "learned": the pushing skills' estimator
  std::string vision;             ///< "", "geometric" or "learned": CoarseReach's localisation
  std::string push = "discrete";  ///< "discrete" or "continuous": the pushing skills' motion
  std::vector<std::pair<std::string, std::string>> sets;  ///< blackboard overrides (--set)
  std::string realism;  ///< "", "ideal" or "realistic" (--realism); "": the scene's <Realism>
  std::string db_file = "trials.db";
  bool no_db = false;
  bool resume = false;
  int max_trials = 0;  ///< > 0: run at most this many trials now, leaving the run unfinished
  bool json = false;
  bool paper = true;       ///< print the paper's rows under ours
  bool one_sided = false;  ///< Table III p: one-sided (multi-stage error smaller)
  std::string shard;       ///< "K/N": only shard K of N of the plan (shard.hpp); empty: every trial
  /// --slurm DIR: write DIR/array.sbatch and DIR/merge.sbatch for a sweep of `shards` shards
  /// (slurm_sweep.hpp) instead of running trials; `submit`: and submit them with sbatch.
  std::string slurm_dir;
  std::string partition;   ///< --partition for both jobs; empty: the cluster's default
  std::string time_limit;  ///< --time of each array task; empty: the partition's default
  int shards = 4;
  bool submit = false;
};

/// Bad input (options, scene, tree, database): the message names the file or option; exit 2.
struct ExperimentBadInput {
  std::string message;
};

/// The arguments (after `c2f`) of the options that change the trials: the protocol and every
/// option but --jobs, --db, --json, --resume, --max-trials, --shard, --slurm and the print options.
/// Precondition: `o` has its defaults filled in (resolve_defaults).
std::vector<std::string> experiment_arguments(const ExperimentOptions& o);

/// The command line of the sweep: "c2f " and experiment_arguments joined by spaces. A run's
/// command (the one --resume looks for) is this, with " --shard K/N" appended for a shard.
std::string canonical_command(const ExperimentOptions& o);

/// Fills in the defaults (objects, trials, files) of `o`.
ExperimentOptions resolve_defaults(ExperimentOptions o);

/// Runs the experiment and prints the table (or --json). Returns the exit code: 0 when the
/// run's trials ran (whatever their outcome). Throws ExperimentBadInput.
int run_experiment(const ExperimentOptions& options);
/// The same, storing the --json summary in `*json` instead of printing anything on stdout.
int run_experiment(const ExperimentOptions& options, nlohmann::ordered_json* json);

}  // namespace c2f::app::experiment
