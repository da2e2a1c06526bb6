// `c2f run TREE [--backend none|sim|mg400] ...`: loads a tree and ticks it with the executor (the sim and
// mg400 backends: app/sim_backend.hpp, app/mg400_backend.hpp).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cctype>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/executor.hpp"
#include "app/mg400_backend.hpp"
#include "app/node_factory.hpp"
#include "app/registry.hpp"
#include "app/run_monitor.hpp"
#include "app/sim_backend.hpp"
#include "app/task_validation.hpp"
#include "app/transition_recorder.hpp"
#include "bt/console_logger.hpp"
#include "bt/load_error.hpp"

namespace c2f::app {
namespace {

struct RunOptions {
  std::string tree_file;
  std::string backend;  ///< empty: sim with --scene, else none (choose_backend)
  std::int64_t max_ticks = 100000;
  double tick_ms = 20.0;
  std::vector<std::string> sets;
  bool verbose = false;
  bool json = false;
  SimRunOptions sim;       // --backend sim (app/sim_backend.hpp)
  Mg400RunOptions mg400;   // --backend mg400 (app/mg400_backend.hpp)
  MonitorOptions monitor;  // --realtime, --groot (app/run_monitor.hpp)
};

struct BadInput {
  std::string message;
};

/// Splits "KEY=VALUE" at the first '='.
std::pair<std::string, std::string> parse_set(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw BadInput{fmt::format("--set '{}': expected KEY=VALUE", text)};
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

/// "--backend 'X': unknown backend; expected none, sim or mg400", with a "did you mean" for a
/// backend named in another case (`Sim`).
std::string unknown_backend_message(const std::string& backend) {
  std::string message = fmt::format("--backend '{}': unknown backend; expected none, sim or mg400", backend);
  std::string lower = backend;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "none" || lower == "sim" || lower == "mg400") message += fmt::format(" (did you mean '{}'?)", lower);
  return message;
}

/// The backend `c2f run` uses: --backend if given, else sim with --scene, else none. A scene
/// with another backend, or robot skills with none, is bad input saying what to add.
std::string choose_backend(const RunOptions& o) {
  const std::string backend = !o.backend.empty() ? o.backend : !o.sim.scene_file.empty() ? "sim" : "none";
  if (backend != "none" && backend != "sim" && backend != "mg400") throw BadInput{unknown_backend_message(backend)};
  if (!o.sim.scene_file.empty() && backend != "sim" && backend != "mg400") {
    throw BadInput{fmt::format("--scene {} runs in the simulator: drop --backend {} (a scene implies --backend sim)",
                               o.sim.scene_file, backend)};
  }
  if (backend == "none") {
    if (const auto skills = robot_skills_used(*make_node_factory(), o.tree_file); !skills.empty()) {
      throw BadInput{
          fmt::format("{}: uses robot skills ({}) and no robot: add --scene SCENE.xml to run it in the "
                      "simulator, or --backend mg400 for the real arm",
                      o.tree_file, fmt::join(skills, ", "))};
    }
  }
  return backend;
}

/// The --set KEY=VALUE pairs, in order (a malformed one throws BadInput).
std::vector<std::pair<std::string, std::string>> parsed_sets(const RunOptions& o) {
  std::vector<std::pair<std::string, std::string>> sets;
  for (const std::string& s : o.sets) sets.push_back(parse_set(s));
  return sets;
}

/// The report of a run without a robot: the status and tick count, with --json the transitions.
void print_no_robot_result(const RunOptions& o, const ExecutionResult& result, const TransitionRecorder& recorder) {
  const std::string status(bt::to_string(result.status));
  if (o.json) {
    nlohmann::ordered_json out;
    out["status"] = status;
    out["ticks"] = result.ticks;
    nlohmann::ordered_json transitions = nlohmann::ordered_json::array();
    for (const bt::Transition& t : recorder.transitions()) {
      transitions.push_back(
          {t.time_s, t.path, std::string(bt::to_string(t.previous)), std::string(bt::to_string(t.current))});
    }
    out["transitions"] = std::move(transitions);
    fmt::print("{}\n", out.dump());
  } else if (result.hit_tick_limit) {
    fmt::print("{}: still RUNNING after {} ticks (--max-ticks), halted at {:.3f} s\n", status, result.ticks,
               result.end_time_s);
  } else {
    fmt::print("{} after {} ticks ({:.3f} s)\n", status, result.ticks, result.end_time_s);
  }
}

/// `--backend none`: ticks the tree on a manual clock with the built-in nodes' effects only.
int run_without_robot(const RunOptions& o) {
  if (!(o.tick_ms > 0.0)) throw BadInput{fmt::format("--tick-ms {}: must be > 0", o.tick_ms)};
  if (o.max_ticks < 0) throw BadInput{fmt::format("--max-ticks {}: must be >= 0", o.max_ticks)};
  const auto sets = parsed_sets(o);
  auto clock = std::make_shared<bt::ManualClock>();
  const auto factory = make_node_factory(clock);
  bt::Tree tree = [&] {
    try {
      return factory->create_tree_from_file(o.tree_file);
    } catch (const bt::LoadError& e) {
      throw BadInput{e.what()};
    }
  }();
  for (const auto& [key, value] : sets) {
    try {
      tree.root_blackboard()->set_from_string(key, value);
    } catch (const std::exception& e) {
      throw BadInput{fmt::format("--set {}={}: {}", key, value, e.what())};
    }
  }
  auto recorder = std::make_shared<TransitionRecorder>();
  if (o.json) tree.add_observer(recorder);
  if (o.verbose) tree.add_observer(std::make_shared<bt::ConsoleLogger>(o.json ? stderr : stdout));

  ExecutorOptions options;
  options.tick_period_s = o.tick_ms / 1000.0;
  options.max_ticks = o.max_ticks;
  Executor executor(tree, clock, options);
  const RunMonitor monitor(o.monitor, tree, *factory, executor);
  ExecutionResult result;
  try {
    result = executor.run();
  } catch (const std::exception& e) {
    throw BadInput{fmt::format("{}: error while ticking: {}", o.tree_file, e.what())};
  }
  print_no_robot_result(o, result, *recorder);
  return result.status == bt::NodeStatus::kSuccess ? kExitSuccess : kExitTaskFailed;
}

int run_tree(const RunOptions& given) {
  RunOptions o = given;
  groot_port(o.monitor);  // a bad --groot port is bad input before anything runs
  o.backend = choose_backend(given);
  if (o.backend == "mg400") {
    // The same checks as `c2f validate` (no scene on the real arm: the blackboard keys) before it moves.
    if (const auto problems = task_problem_lines(o.tree_file, nullptr, parsed_sets(o)); !problems.empty()) {
      throw BadInput{fmt::format("{}", fmt::join(problems, "\n"))};
    }
  }
  if (o.backend == "sim" || o.backend == "mg400") {
    const RunRequest request{o.tree_file, parsed_sets(o),           o.json,   o.verbose, o.tick_ms / 1000.0,
                             o.max_ticks, "c2f run " + o.tree_file, o.monitor};
    return o.backend == "sim" ? run_sim(request, o.sim) : run_mg400(request, o.mg400, o.sim);
  }
  if (o.backend != "none") throw BadInput{unknown_backend_message(o.backend)};
  return run_without_robot(o);
}

}  // namespace

void add_run_command(CLI::App& app, CommandContext& context) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Tick a behaviour tree until it stops RUNNING");
  cmd->add_option("tree", o->tree_file, "Behaviour-tree XML file")->required();
  cmd->add_option(
      "--backend", o->backend,
      "none (built-in and Scripted nodes only), sim (the simulated cell: --scene) or mg400 (the arm: --ip); "
      "default: sim with --scene, else none");
  cmd->add_option("--max-ticks", o->max_ticks, "Stop (and halt the tree) after N ticks")->capture_default_str();
  cmd->add_option("--tick-ms", o->tick_ms, "Clock advance per tick, in ms (50 Hz default)")->capture_default_str();
  cmd->add_option("--set", o->sets, "KEY=VALUE: write a root blackboard entry before the first tick");
  cmd->add_flag("--verbose", o->verbose, "Print every transition: time, path, previous -> new");
  cmd->add_flag("--json", o->json,
                "Print one JSON object. none: {\"status\", \"ticks\", \"transitions\": [[t_s, path, prev, new], ...]}; "
                "sim and mg400: the trial's status, times, final poses and reason, without transitions (those are in "
                "the trial database); keys in docs/running.md");
  add_sim_options(*cmd, o->sim);
  add_mg400_options(*cmd, o->mg400);
  add_monitor_options(*cmd, o->monitor);
  cmd->callback([o, &context] {
    try {
      context.exit_code = run_tree(*o);
    } catch (const SimBadInput& e) {
      fmt::print(stderr, "{}\n", e.message);
      context.exit_code = kExitBadInput;
    } catch (const BadInput& e) {
      fmt::print(stderr, "{}\n", e.message);
      context.exit_code = kExitBadInput;
    }
  });
}

}  // namespace c2f::app
