// `c2f experiment coarse|fine`: the paper's Table II and Table III protocols in simulation
// (app/experiment/experiment.hpp), logged to the trial database and printed beside the paper.
#include <fmt/format.h>

#include <memory>

#include "app/experiment/experiment.hpp"
#include "app/experiment/friction_sweep.hpp"
#include "app/registry.hpp"

namespace c2f::app {
namespace {

using experiment::ExperimentOptions;
using experiment::Protocol;

struct CliOptions {
  ExperimentOptions run;
  std::vector<std::string> sets;
  std::string friction;  ///< --friction TABLE,SENSOR
};

void add_common(CLI::App& cmd, CliOptions& o, Protocol protocol) {
  cmd.add_option("--objects", o.run.objects, "Catalogue objects (default: cuboid,hexagon,octagon)")->delimiter(',');
  const bool coarse = protocol == Protocol::kCoarse;
  cmd.add_option("--trials", o.run.trials,
                 coarse ? "Trials per object (default 10)" : "Trials per object and method (default 30)");
  cmd.add_option("--seed", o.run.seed, "Seed of the run: every trial's seed derives from it")
      ->capture_default_str()
      ->check(seed_range());
  cmd.add_option("--jobs,-j", o.run.jobs,
                 "Trials run in parallel (worker processes); results are identical for any value")
      ->capture_default_str();
  cmd.add_option("--scene", o.run.scene_file, "Scene XML (default: sim/scenes/push_single.xml)");
  cmd.add_option("--vision", o.run.vision, "CoarseReach localisation on every node that has the port")
      ->check(CLI::IsMember({"geometric", "learned"}));
  cmd.add_option("--set", o.sets, "Blackboard entry KEY=VALUE (after the scene's <Blackboard>)");
  cmd.add_option("--db", o.run.db_file, "Trial database to log the run to")->capture_default_str();
  cmd.add_flag("--no-db", o.run.no_db, "Do not keep the run (an in-memory database)");
  cmd.add_flag("--resume", o.run.resume,
               "Continue the last unfinished run of the same command, skipping logged trials");
  cmd.add_option("--max-trials", o.run.max_trials,
                 "Run at most this many trials now; the run stays unfinished (--resume)");
  cmd.add_flag("--json", o.run.json, "Machine-readable summary");
  cmd.add_flag_callback(
      "--no-paper", [&o] { o.run.paper = false; }, "Do not print the paper's rows: exactly `c2f db summary --run N`");
  cmd.add_option("--shard", o.run.shard,
                 "Run only shard K of N of the trial plan (trial i when i mod N = K-1), e.g. 2/4");
  cmd.add_option("--slurm", o.run.slurm_dir,
                 "Write DIR/array.sbatch (a job array, one task per shard) and DIR/merge.sbatch; run no trials");
  cmd.add_option("--partition", o.run.partition, "--slurm: the Slurm partition of both jobs");
  cmd.add_option("--time", o.run.time_limit, "--slurm: the time limit of each array task (Slurm's --time)");
  cmd.add_option("--shards", o.run.shards, "--slurm: number of shards (array tasks)")->capture_default_str();
  cmd.add_flag("--submit", o.run.submit, "--slurm: submit both jobs with sbatch and print their ids");
  cmd.add_option("--realism", o.run.realism,
                 "Simulator error model: ideal | realistic (default: the scene's <Realism>)")
      ->check(CLI::IsMember({"ideal", "realistic"}));
}

}  // namespace

void add_experiment_command(CLI::App& app, CommandContext& context) {
  CLI::App* experiment = app.add_subcommand("experiment", "The paper's experiments in simulation (Tables II and III)");
  experiment->require_subcommand(1);
  for (const Protocol protocol : {Protocol::kCoarse, Protocol::kFine}) {
    auto o = std::make_shared<CliOptions>();
    o->run.protocol = protocol;
    const bool fine = protocol == Protocol::kFine;
    CLI::App* cmd = experiment->add_subcommand(
        fine ? "fine" : "coarse",
        fine ? "Table III: single-stage, vision-only and multi-stage pushing from 3 initial positions to a fixed target"
             : "Table II: coarse localisation of objects at random poses");
    add_common(*cmd, *o, protocol);
    if (fine) {
      cmd->add_option("--methods", o->run.methods,
                      "single, vision (the vision-only baseline: look, push straight toward the target, look again; "
                      "no touch), multi; any of them")
          ->delimiter(',')
          ->check(CLI::IsMember({"single", "vision", "multi"}))
          ->capture_default_str();
      cmd->add_option("--vision-tree", o->run.vision_tree_file, "Vision-only tree (default trees/vision_only.xml)");
      cmd->add_option("--friction", o->friction,
                      "Object-table and sensor friction of every trial, TABLE,SENSOR (sets <Table friction>, "
                      "<Tactile friction> and each catalogue object's friction)");
      cmd->add_flag("--friction-sweep", o->run.friction_sweep,
                    "Run the friction corners (object-table 0.065 and 0.6 x sensor 0.3 and 1.0), one run each; "
                    "default --trials 10 and --methods multi; prints success and mean errors per object and corner");
      cmd->add_option("--tree", o->run.tree_file,
                      "Multi-stage tree (default trees/push_to_pose.xml; e.g. trees/push_with_retry.xml)");
      cmd->add_option("--single-tree", o->run.single_tree_file, "Single-stage tree (default trees/single_stage.xml)");
      cmd->add_option("--tactile", o->run.tactile, "Contact-pose estimator of every pushing skill")
          ->check(CLI::IsMember({"geometric", "learned"}));
      cmd->add_option("--push", o->run.push, "Pushing motion")
          ->check(CLI::IsMember({"discrete", "continuous"}))
          ->capture_default_str();
      cmd->add_flag("--one-sided", o->run.one_sided, "p that the multi-stage error is smaller (the paper's wording)");
    }
    cmd->callback([o, cmd, &context] {
      try {
        ExperimentOptions run = o->run;
        if (run.slurm_dir.empty()) {
          for (const char* flag : {"--partition", "--time", "--shards", "--submit"}) {
            if (cmd->count(flag) > 0)
              throw experiment::ExperimentBadInput{fmt::format("{}: only with --slurm DIR", flag)};
          }
        } else if (cmd->count("--db") > 0) {
          throw experiment::ExperimentBadInput{"--db: not with --slurm (the shards write DIR/shard_K.db)"};
        }
        for (const std::string& s : o->sets) {
          const auto eq = s.find('=');
          if (eq == std::string::npos || eq == 0) {
            throw experiment::ExperimentBadInput{fmt::format("--set '{}': expected KEY=VALUE", s)};
          }
          run.sets.emplace_back(s.substr(0, eq), s.substr(eq + 1));
        }
        if (!o->friction.empty()) {
          try {
            run.friction = experiment::parse_friction_argument(o->friction);
          } catch (const std::invalid_argument& e) {
            throw experiment::ExperimentBadInput{e.what()};
          }
        }
        if (run.friction_sweep && cmd->count("--methods") == 0) run.methods = {"multi"};
        context.exit_code = experiment::run_experiment(run);
      } catch (const experiment::ExperimentBadInput& e) {
        fmt::print(stderr, "c2f experiment: {}\n", e.message);
        context.exit_code = kExitBadInput;
      }
    });
  }
}

}  // namespace c2f::app
