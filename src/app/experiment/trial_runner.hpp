#pragma once
// One simulated trial, in-process and self-contained: its own SimRobot, factory, tree and clock,
// nothing shared and mutable but the simulator's process-wide random generator (so concurrent
// trials run in separate processes: parallel_runner.hpp). Everything the database wants about
// the trial is returned (not written), for the caller to log in order.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "app/experiment/trial_plan.hpp"
#include "db/records.hpp"
#include "sim/scene.hpp"

namespace c2f::app::experiment {

/// What every trial of a run shares (read-only while trials run).
struct TrialSetup {
  std::string tree_xml;     ///< the tree to run (port overrides already applied)
  std::string tree_source;  ///< its file, for messages and <include> paths
  /// Root blackboard entries (the scene's <Blackboard>, then overrides), as text.
  std::vector<std::pair<std::string, std::string>> blackboard;
  double tick_period_s = 0.02;
  std::int64_t max_ticks = 30000;  ///< 10 simulated minutes at 50 Hz
  std::string models_dir = "models";
  /// Record the error against the blackboard's "target" (fine); coarse trials have none.
  bool has_target = true;
};

/// A finished trial and its rows, ready for db::TrialLogger (begin_trial ... end_trial).
struct TrialOutcome {
  db::TrialInfo info;
  db::TrialResult result;
  std::vector<db::TransitionRow> transitions;
  std::vector<db::SkillEvent> skill_events;
  std::vector<db::Localisation> localisations;
  std::vector<db::Sample> samples;
};

/// Runs `spec` on `scene` (the trial's scene, see trial_plan.hpp) with `setup`. Errors while
/// ticking become a trial with status fault and the error as its reason, with the ticks and
/// simulated time reached; never throws for them.
/// Throws for bad input only (a tree or blackboard value that does not load), which the caller
/// checks once before running trials (check_trial_setup).
TrialOutcome run_trial(const TrialSpec& spec, const sim::Scene& scene, const TrialSetup& setup);

/// The row of a trial that did not finish because the process running it died: status fault
/// with `reason`, the trial's identity, initial pose and target as run_trial records them, no
/// final pose, errors, ticks or events (they died with the process). Throws as run_trial.
TrialOutcome lost_trial(const TrialSpec& spec, const sim::Scene& scene, const TrialSetup& setup,
                        const std::string& reason);

/// Loads the tree and writes the blackboard entries once, without running: throws
/// std::runtime_error with a message naming the file or the key for bad input.
void check_trial_setup(const sim::Scene& scene, const TrialSetup& setup);

}  // namespace c2f::app::experiment
