#pragma once
// The trial plans of the paper's protocols (§IV.A), as plain data: which object, method, initial
// position and orientation stratum, and the per-trial seed. A plan depends only on its inputs, so
// every trial can be run on its own (in any order, in any process) and give the same result.
//
// Table III (fine): for each object and method, `trials` trials over the scene's named initial
// positions (round-robin: trial j at position j mod P), each perturbed uniformly in x and y by the
// scene's <Perturbation> half-widths and in yaw by up to its theta: orientation 0 turns the
// object by [-θ, 0), orientation 1 by [0, +θ] (Table IV's two orientations per position).
// Friction and mass are randomised by the scene's <Randomisation>. The seed of trial j depends on
// (run seed, object, j) and not on the method, so single- and multi-stage see the same starts.
//
// Table II (coarse): for each object, `trials` poses uniform in a workspace region, any yaw.
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/pose.hpp"
#include "sim/scene.hpp"

namespace c2f::app::experiment {

struct TrialSpec {
  int index = 0;              ///< position in the plan; the trial_index in the database
  std::string object;         ///< catalogue name
  std::string method;         ///< "coarse", "single" or "multi"
  int position_index = 0;     ///< fine: which <InitialPose>; coarse: 0
  int orientation_index = 0;  ///< fine: yaw stratum 0 (turned -) or 1 (turned +); coarse: 0
  std::string initial_name;   ///< fine: the <InitialPose> name; coarse: empty
  std::uint64_t seed = 0;     ///< the trial's simulation seed (placement, randomisation, noise)
};

/// The planar region (table frame, m and rad) the coarse protocol places objects in.
struct PlacementRegion {
  double x_min_m = 0.23, x_max_m = 0.35;
  double y_min_m = -0.08, y_max_m = 0.08;
  double theta_min_rad = -3.14159265358979323846, theta_max_rad = 3.14159265358979323846;
};

/// A seed from the run's seed and the trial's identity (splitmix64 over FNV-1a of `object`).
std::uint64_t trial_seed(std::uint64_t run_seed, const std::string& object, int repetition);

/// Objects × methods × trials, in that nesting order. Preconditions: `initial_positions` is not
/// empty, trials >= 1.
std::vector<TrialSpec> fine_plan(const std::vector<std::string>& objects, const std::vector<std::string>& methods,
                                 int trials, const std::vector<sim::NamedPose>& initial_positions,
                                 std::uint64_t run_seed);

/// Objects × trials, method "coarse". Precondition: trials >= 1.
std::vector<TrialSpec> coarse_plan(const std::vector<std::string>& objects, int trials, std::uint64_t run_seed);

/// The scene of one fine trial: object 0 of `base` becomes `spec.object`, placed by the ranges of
/// the protocol around `spec.initial_name`. Throws sim::InputError for an unknown object or pose.
sim::Scene fine_trial_scene(const sim::Scene& base, const TrialSpec& spec);
/// The scene of one coarse trial: object 0 becomes `spec.object`, placed anywhere in `region`.
sim::Scene coarse_trial_scene(const sim::Scene& base, const TrialSpec& spec, const PlacementRegion& region);

}  // namespace c2f::app::experiment
