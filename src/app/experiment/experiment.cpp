#include "app/experiment/experiment.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include <unistd.h>
#include "app/experiment/friction_sweep.hpp"
#include "app/experiment/methods.hpp"
#include "app/experiment/paper_reference.hpp"
#include "app/experiment/parallel_runner.hpp"
#include "app/experiment/port_overrides.hpp"
#include "app/experiment/results_json.hpp"
#include "app/experiment/shard.hpp"
#include "app/experiment/slurm_sweep.hpp"
#include "app/experiment/trial_plan.hpp"
#include "app/experiment/trial_runner.hpp"
#include "app/progress.hpp"
#include "app/sim_backend.hpp"
#include "db/database.hpp"
#include "db/queries.hpp"
#include "db/tables.hpp"
#include "db/trial_logger.hpp"
#include "nodes/register_skills.hpp"
#include "sim/input_error.hpp"

namespace c2f::app::experiment {
namespace {

/// The Table II protocol's tree: CoarseReach from wherever the arm starts (its home pose).
constexpr const char* kCoarseTreeSource = "<built-in coarse localisation tree>";
constexpr const char* kCoarseTreeXml = R"(<?xml version="1.0"?>
<root BTCPP_format="4" main_tree_to_execute="CoarseLocalisation">
  <BehaviorTree ID="CoarseLocalisation">
    <CoarseReach look_from="{look_from}" object_pose="{object_pose}" object_size="{object_size}"/>
  </BehaviorTree>
</root>
)";

const std::vector<std::string> kSimulatedSet{"cuboid", "hexagon", "octagon"};

std::string read_text(const std::string& path, const char* what) {
  std::ifstream in(path);
  if (!in) throw ExperimentBadInput{fmt::format("{} {}: cannot read the file", what, path)};
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct MethodSetup {
  std::string method;
  std::string tree_file;  ///< empty for the built-in coarse tree
  TrialSetup setup;
};

/// The trees of the run with the ablation ports set, checked to load.
std::vector<MethodSetup> make_setups(const ExperimentOptions& o, const sim::Scene& scene) {
  std::vector<PortOverride> overrides;
  std::vector<std::string> flags;
  if (!o.vision.empty()) overrides.push_back({"vision", o.vision}), flags.push_back("--vision");
  if (o.protocol == Protocol::kFine) {
    if (!o.tactile.empty()) overrides.push_back({"tactile", o.tactile}), flags.push_back("--tactile");
    if (o.push != "discrete") overrides.push_back({"push", o.push}), flags.push_back("--push");
  }
  bt::Factory catalogue;  // node types and ports only: no robot
  nodes::register_skills(catalogue, nullptr);

  std::vector<MethodSetup> setups;
  const std::vector<std::string> methods =
      o.protocol == Protocol::kCoarse ? std::vector<std::string>{"coarse"} : o.methods;
  for (const std::string& method : methods) {
    MethodSetup m;
    m.method = method;
    m.tree_file = method == "coarse" ? "" : method_tree_file(o, method);
    const std::string source = m.tree_file.empty() ? kCoarseTreeSource : m.tree_file;
    const std::string xml = m.tree_file.empty() ? kCoarseTreeXml : read_text(m.tree_file, "--tree");
    OverriddenTree tree;
    try {
      tree = apply_port_overrides(xml, source, catalogue, overrides);
    } catch (const std::exception& e) {
      throw ExperimentBadInput{e.what()};
    }
    for (std::size_t i = 0; i < overrides.size(); ++i) {
      if (tree.applied[i] > 0) continue;
      throw ExperimentBadInput{
          fmt::format("{} {}: no node of {} has a '{}' port", flags[i], overrides[i].value, source, overrides[i].port)};
    }
    m.setup.tree_xml = tree.xml;
    m.setup.tree_source = source;
    m.setup.blackboard = scene.blackboard;
    m.setup.blackboard.insert(m.setup.blackboard.end(), o.sets.begin(), o.sets.end());
    m.setup.models_dir = find_data_file("models");
    m.setup.has_target = method != "coarse";
    setups.push_back(std::move(m));
  }
  return setups;
}

sim::Scene trial_scene(const ExperimentOptions& o, const sim::Scene& base, const TrialSpec& spec) {
  return o.protocol == Protocol::kCoarse ? coarse_trial_scene(base, spec, PlacementRegion{})
                                         : fine_trial_scene(base, spec);
}

void log_outcome(db::TrialLogger& logger, TrialOutcome&& outcome) {
  logger.begin_trial(outcome.info);
  for (db::TransitionRow& row : outcome.transitions) logger.log_transition(std::move(row));
  for (const db::SkillEvent& row : outcome.skill_events) logger.log_skill_event(row);
  for (const db::Localisation& row : outcome.localisations) logger.log_localisation(row);
  for (const db::Sample& row : outcome.samples) logger.log_sample(row);
  logger.end_trial(outcome.result);
}

/// The logger of this invocation: a new run, or the last unfinished run of the same command.
std::unique_ptr<db::TrialLogger> open_run(db::Database& database, const ExperimentOptions& o,
                                          const std::string& command, const sim::Scene& scene,
                                          const std::vector<MethodSetup>& setups, bool& resumed) {
  resumed = false;
  if (o.resume) {
    const std::vector<db::RunRow> runs = db::list_runs(database);
    for (auto it = runs.rbegin(); it != runs.rend(); ++it) {
      if (it->command != command) continue;
      if (it->status != "running" && it->status != "aborted") break;  // the last such run is finished
      resumed = true;
      return std::make_unique<db::TrialLogger>(db::TrialLogger::resume(database, it->id));
    }
    fmt::print(stderr, "--resume: no unfinished run of `{}` in {}; starting a new run\n", command, o.db_file);
  }
  db::RunInfo run;
  run.command = command;
  const MethodSetup& main = setups.back();  // the multi-stage tree (or the coarse tree)
  run.tree_file = main.tree_file.empty() ? kCoarseTreeSource : main.tree_file;
  run.tree_xml = main.setup.tree_xml;
  run.scene_file = o.scene_file;
  run.scene_xml = read_text(o.scene_file, "--scene");
  run.backend = "sim";
  run.seed = static_cast<std::int64_t>(o.seed);
  run.realism = sim::realism_label(scene.realism);
  return std::make_unique<db::TrialLogger>(database, run);
}

/// FNV-1a (64 bit, hex) of the run's trees after the port overrides, method by method: what the
/// sweep identity compares (docs/cluster.md); a change detector, not a cryptographic digest.
std::string trees_hash(const std::vector<MethodSetup>& setups) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  const auto add = [&h](const std::string& text) {
    for (const char c : text) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
    h = (h ^ 0xffU) * 0x100000001b3ULL;  // a separator no XML text contains
  };
  for (const MethodSetup& m : setups) {
    add(m.method);
    add(m.setup.tree_xml);
  }
  return fmt::format("{:016x}", h);
}

/// Writes the sweep identity (migration 3's columns) into the run row; idempotent, so a resumed
/// run gets it too.
void record_sweep(db::Database& database, std::int64_t run_id, const std::optional<ShardSpec>& shard,
                  const std::string& sweep_command, const std::string& trees) {
  db::Statement update = database.prepare(
      "UPDATE runs SET shard_index = ?1, shard_count = ?2, sweep_command = ?3, trees_hash = ?4 WHERE id = ?5");
  if (shard) {
    update.bind(1, shard->index).bind(2, shard->count);
  } else {
    update.bind_null(1).bind_null(2);
  }
  update.bind(3, sweep_command).bind(4, trees).bind(5, run_id).run();
}

/// The last run of `command` in the database if it is finished.
std::optional<std::int64_t> finished_run(db::Database& database, const std::string& command) {
  const std::vector<db::RunRow> runs = db::list_runs(database);
  for (auto it = runs.rbegin(); it != runs.rend(); ++it) {
    if (it->command == command) return it->status == "finished" ? std::optional(it->id) : std::nullopt;
  }
  return std::nullopt;
}

/// The run's trials that did not succeed, counted by method, object and reason (numbers in the
/// reason shown as "#", so near-identical reasons group).
std::string failure_summary(db::Database& database, std::int64_t run_id) {
  std::map<std::string, int> reasons;
  int n = 0;
  for (const db::TrialRow& t : db::list_trials(database, run_filter(run_id))) {
    if (t.result.status == db::TrialStatus::kSuccess) continue;
    ++n;
    static const std::regex number("-?[0-9]+(\\.[0-9]+)?");
    ++reasons[fmt::format("{} {}: {}", t.info.method, t.info.object, std::regex_replace(t.result.reason, number, "#"))];
  }
  if (n == 0) return {};
  std::string text = fmt::format("not successful: {} trial(s)\n", n);
  for (const auto& [reason, count] : reasons) text += fmt::format("  {} x{}\n", reason, count);
  return text;
}

}  // namespace

ExperimentOptions resolve_defaults(ExperimentOptions o) {
  if (o.objects.empty()) o.objects = kSimulatedSet;
  if (o.trials == -1) o.trials = o.protocol == Protocol::kCoarse ? 10 : 30;
  if (o.scene_file.empty()) o.scene_file = find_data_file("sim/scenes/push_single.xml");
  if (o.tree_file.empty()) o.tree_file = find_data_file("trees/push_to_pose.xml");
  if (o.single_tree_file.empty()) o.single_tree_file = find_data_file("trees/single_stage.xml");
  if (o.vision_tree_file.empty()) o.vision_tree_file = default_vision_tree_file();
  return o;
}

std::vector<std::string> experiment_arguments(const ExperimentOptions& o) {
  const bool fine = o.protocol == Protocol::kFine;
  std::vector<std::string> a{"experiment", fine ? "fine" : "coarse",
                             "--objects",  fmt::format("{}", fmt::join(o.objects, ",")),
                             "--trials",   std::to_string(o.trials)};
  if (fine) a.insert(a.end(), {"--methods", fmt::format("{}", fmt::join(o.methods, ","))});
  a.insert(a.end(), {"--seed", std::to_string(o.seed), "--scene", o.scene_file});
  if (fine) {
    if (std::find(o.methods.begin(), o.methods.end(), "multi") != o.methods.end())
      a.insert(a.end(), {"--tree", o.tree_file});
    if (std::find(o.methods.begin(), o.methods.end(), "single") != o.methods.end()) {
      a.insert(a.end(), {"--single-tree", o.single_tree_file});
    }
    if (std::find(o.methods.begin(), o.methods.end(), "vision") != o.methods.end()) {
      a.insert(a.end(), {"--vision-tree", o.vision_tree_file});
    }
    if (o.friction) a.insert(a.end(), {"--friction", friction_argument(*o.friction)});
    if (!o.tactile.empty()) a.insert(a.end(), {"--tactile", o.tactile});
    if (o.push != "discrete") a.insert(a.end(), {"--push", o.push});
  }
  if (!o.vision.empty()) a.insert(a.end(), {"--vision", o.vision});
  if (!o.realism.empty()) a.insert(a.end(), {"--realism", o.realism});
  for (const auto& [k, v] : o.sets) a.insert(a.end(), {"--set", fmt::format("{}={}", k, v)});
  return a;
}

std::string canonical_command(const ExperimentOptions& o) {
  return fmt::format("c2f {}", fmt::join(experiment_arguments(o), " "));
}

namespace {

/// --shard, once the options that cannot go with it or with --slurm are checked.
std::optional<ShardSpec> checked_shard(const ExperimentOptions& o) {
  if (o.trials < 1) throw ExperimentBadInput{fmt::format("--trials {}: must be >= 1", o.trials)};
  if (o.jobs < 1) throw ExperimentBadInput{fmt::format("--jobs {}: must be >= 1", o.jobs)};
  if (o.max_trials < 0) throw ExperimentBadInput{fmt::format("--max-trials {}: must be >= 0", o.max_trials)};
  if (o.protocol == Protocol::kFine && o.methods.empty()) {
    throw ExperimentBadInput{"--methods: give single, vision, multi or several"};
  }
  const std::optional<ShardSpec> shard = o.shard.empty() ? std::nullopt : std::optional(parse_shard_spec(o.shard));
  if (!o.slurm_dir.empty()) {
    if (shard) throw ExperimentBadInput{"--shard: not with --slurm (the array job gives each task its shard)"};
    if (o.no_db) throw ExperimentBadInput{"--no-db: not with --slurm (the shards write DIR/shard_K.db)"};
    if (o.shards < 1) throw ExperimentBadInput{fmt::format("--shards {}: must be >= 1", o.shards)};
  }
  return shard;
}

/// The scene with --realism, checked to take every object of --objects (and, for the fine
/// protocol, to name initial poses).
sim::Scene load_experiment_scene(const ExperimentOptions& o) {
  sim::Scene scene;
  try {
    scene = sim::load_scene(o.scene_file);
    if (!o.realism.empty()) sim::set_realism_profile(scene, o.realism);
    if (o.friction) set_friction_corner(scene, *o.friction);
    for (const std::string& object : o.objects) {
      sim::Scene probe = scene;
      sim::set_object_type(probe, 0, object);
    }
  } catch (const sim::InputError& e) {
    throw ExperimentBadInput{e.what()};
  }
  if (o.protocol == Protocol::kFine && scene.initial_poses.empty()) {
    throw ExperimentBadInput{
        fmt::format("{}: the fine protocol needs <InitialPose name=... pose=.../> entries", o.scene_file)};
  }
  return scene;
}

/// Runs the trials `todo` (o.jobs at a time), logging each in plan order with progress lines;
/// returns how many ran.
int run_and_log(const ExperimentOptions& o, const sim::Scene& scene, const std::vector<TrialSpec>& todo,
                const std::map<std::string, const TrialSetup*>& setup_of, const char* label, db::TrialLogger& logger) {
  int ran = 0;
  Progress progress(label, static_cast<int>(todo.size()));
  try {
    run_trials(
        todo, o.jobs,
        [&](const TrialSpec& spec) { return run_trial(spec, trial_scene(o, scene, spec), *setup_of.at(spec.method)); },
        [&](const TrialSpec& spec, const std::string& reason) {
          return lost_trial(spec, trial_scene(o, scene, spec), *setup_of.at(spec.method), reason);
        },
        [&](const TrialSpec&, TrialOutcome&& outcome) {
          const bool ok = outcome.result.status == db::TrialStatus::kSuccess;
          log_outcome(logger, std::move(outcome));
          ++ran;
          progress.advance(!ok);
        });
  } catch (const db::DbError& e) {
    throw ExperimentBadInput{fmt::format("--db {}: {}", o.db_file, e.what())};
  }
  return ran;
}

/// How much of the plan a run did.
struct RunCounts {
  int ran = 0;              ///< trials run now
  std::size_t logged = 0;   ///< trials in the database, with those of earlier (resumed) runs
  std::size_t planned = 0;  ///< trials of the plan (the shard's)
  bool complete = false;
  double wall_s = 0;
};

/// The text report: the paper's table with the reference rows (unless --no-paper), the
/// failures, and where the run was logged.
void print_results(const ExperimentOptions& o, db::Database& database, std::int64_t run_id, const RunCounts& counts) {
  const char* label = o.protocol == Protocol::kCoarse ? "coarse" : "fine";
  const int ran = counts.ran;
  const double wall_s = counts.wall_s;
  if (o.protocol == Protocol::kCoarse) {
    const auto reference = paper_table2(o.objects);
    fmt::print("{}", db::format_table2(db::table2_summary(database, run_id), o.paper ? &reference : nullptr, "paper"));
  } else {
    const auto reference = paper_table3(o.objects);
    fmt::print("{}", db::format_table3(db::table3_summary(database, run_id), o.paper ? &reference : nullptr, "paper",
                                       o.one_sided));
  }
  if (o.paper) fmt::print("{}", paper_reference_note(o.objects));
  fmt::print("{}", failure_summary(database, run_id));
  if (o.no_db) {
    fmt::print("{} trials in {:.1f} s wall (not logged: --no-db)\n", ran, wall_s);
  } else {
    const std::string next = counts.complete
                                 ? fmt::format("; `c2f db summary --table {} --run {}{}` prints this table",
                                               label[0] == 'c' ? 2 : 3, run_id, o.one_sided ? " --one-sided" : "")
                                 : "; unfinished: continue with --resume";
    fmt::print("run {} in {}: {} trials run now, {}/{} logged, {:.1f} s wall{}\n", run_id, o.db_file, ran,
               counts.logged, counts.planned, wall_s, next);
  }
}

/// Each method's setup by name, each loaded once on the first trial's scene (bad input throws).
std::map<std::string, const TrialSetup*> checked_setups(const ExperimentOptions& o, const sim::Scene& scene,
                                                        const std::vector<MethodSetup>& setups,
                                                        const TrialSpec& first) {
  std::map<std::string, const TrialSetup*> setup_of;
  for (const MethodSetup& m : setups) {
    setup_of[m.method] = &m.setup;
    try {
      check_trial_setup(trial_scene(o, scene, first), m.setup);
    } catch (const std::exception& e) {
      throw ExperimentBadInput{e.what()};
    }
  }
  return setup_of;
}

/// The line that says what is about to run (text output only).
void print_plan(const ExperimentOptions& o, const sim::Scene& scene, std::size_t planned, std::size_t full_plan,
                const std::optional<ShardSpec>& shard, std::int64_t resumed_run, std::size_t done) {
  const char* label = o.protocol == Protocol::kCoarse ? "coarse" : "fine";
  fmt::print("c2f experiment {}: {} trials ({} object(s) x {}{} trials{}), seed {}, realism {}, {} job(s){}\n", label,
             planned, o.objects.size(),
             o.protocol == Protocol::kFine ? fmt::format("{} method(s) x ", o.methods.size()) : "", o.trials,
             shard ? fmt::format("; shard {} of the {}", to_string(*shard), full_plan) : "", o.seed,
             sim::realism_label(scene.realism), o.jobs,
             resumed_run != 0 ? fmt::format("; resuming run {} ({} trials already logged)", resumed_run, done) : "");
  std::fflush(stdout);
}

/// --no-db: a scratch database file (SQLite's :memory: cannot use WAL), removed with its WAL
/// files when the run ends.
struct ScratchDatabase {
  std::filesystem::path path;
  ScratchDatabase() = default;
  ScratchDatabase(const ScratchDatabase&) = delete;
  ScratchDatabase& operator=(const ScratchDatabase&) = delete;
  ~ScratchDatabase() {
    if (path.empty()) return;
    std::error_code ignored;
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + suffix, ignored);
  }
};

/// The trials of `plan` not in `done` (a resumed run's), at most `max_trials` of them (0: all).
std::vector<TrialSpec> trials_to_run(const std::vector<TrialSpec>& plan, const std::set<int>& done, int max_trials) {
  std::vector<TrialSpec> todo;
  for (const TrialSpec& t : plan) {
    if (!done.contains(t.index)) todo.push_back(t);
  }
  if (max_trials > 0 && static_cast<int>(todo.size()) > max_trials) todo.resize(static_cast<std::size_t>(max_trials));
  return todo;
}

}  // namespace

int run_experiment(const ExperimentOptions& options) {
  if (options.friction_sweep) return run_friction_sweep(options);
  return run_experiment(options, nullptr);
}

int run_experiment(const ExperimentOptions& options, nlohmann::ordered_json* json) {
  const auto wall_start = std::chrono::steady_clock::now();
  ExperimentOptions o = resolve_defaults(options);
  if (json != nullptr) o.json = true;
  const std::optional<ShardSpec> shard = checked_shard(o);
  const sim::Scene scene = load_experiment_scene(o);

  const std::vector<TrialSpec> full_plan = o.protocol == Protocol::kCoarse
                                               ? coarse_plan(o.objects, o.trials, o.seed)
                                               : fine_plan(o.objects, o.methods, o.trials, scene.initial_poses, o.seed);
  const std::vector<TrialSpec> plan = shard ? shard_plan(full_plan, *shard) : full_plan;
  const std::vector<MethodSetup> setups = make_setups(o, scene);
  const std::map<std::string, const TrialSetup*> setup_of = checked_setups(o, scene, setups, full_plan.front());

  const std::string sweep_command = canonical_command(o);
  if (!o.slurm_dir.empty()) return write_slurm_sweep(o, experiment_arguments(o), sweep_command, full_plan.size());
  const std::string command = shard ? fmt::format("{} --shard {}", sweep_command, to_string(*shard)) : sweep_command;
  ScratchDatabase scratch;
  if (o.no_db) {
    scratch.path = std::filesystem::temp_directory_path() / fmt::format("c2f-experiment-{}-{}.db", ::getpid(), o.seed);
  }
  std::optional<db::Database> database;
  std::unique_ptr<db::TrialLogger> logger;
  bool resumed = false;
  std::set<int> done;
  try {
    database.emplace(db::Database::open(o.no_db ? scratch.path.string() : o.db_file, db::OpenMode::kReadWrite));
    // A shard's database holds one run of the shard: --resume of a finished shard has nothing
    // left to do (a Slurm task run again after its shard finished), so it does not start another.
    if (const std::optional<std::int64_t> finished =
            shard && o.resume ? finished_run(*database, command) : std::nullopt) {
      fmt::print(stderr, "--resume: shard {} is finished (run {} in {}); nothing to do\n", to_string(*shard), *finished,
                 o.db_file);
      if (o.json) {
        fmt::print("{}\n", results_json(*database, *finished, o.protocol == Protocol::kCoarse, o.objects, o.methods,
                                        o.one_sided, *finished, 0.0)
                               .dump());
      }
      return 0;
    }
    logger = open_run(*database, o, command, scene, setups, resumed);
    if (resumed) done = logger->completed_trial_indices();
    record_sweep(*database, logger->run_id(), shard, sweep_command, trees_hash(setups));
  } catch (const db::DbError& e) {
    throw ExperimentBadInput{fmt::format("--db {}: {}", o.db_file, e.what())};
  }

  const std::vector<TrialSpec> todo = trials_to_run(plan, done, o.max_trials);

  const char* label = o.protocol == Protocol::kCoarse ? "coarse" : "fine";
  if (!o.json) print_plan(o, scene, plan.size(), full_plan.size(), shard, resumed ? logger->run_id() : 0, done.size());
  const int ran = run_and_log(o, scene, todo, setup_of, label, *logger);
  const bool complete = done.size() + static_cast<std::size_t>(ran) == plan.size();
  if (complete) logger->finish_run(db::RunStatus::kFinished);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const std::int64_t run_id = logger->run_id();

  if (o.json) {
    nlohmann::ordered_json out = results_json(*database, run_id, o.protocol == Protocol::kCoarse, o.objects, o.methods,
                                              o.one_sided, o.no_db ? std::nullopt : std::optional(run_id), wall_s);
    out["realism"] = sim::realism_label(scene.realism);
    if (json != nullptr) {
      *json = std::move(out);
      return 0;
    }
    fmt::print("{}\n", out.dump());
    return 0;
  }
  print_results(o, *database, run_id,
                {ran, done.size() + static_cast<std::size_t>(ran), plan.size(), complete, wall_s});
  return 0;
}

}  // namespace c2f::app::experiment
