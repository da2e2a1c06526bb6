#include "app/experiment/trial_runner.hpp"

#include <fmt/format.h>

#include <chrono>
#include <map>
#include <memory>
#include <stdexcept>

#include "app/executor.hpp"
#include "app/trial_metrics.hpp"
#include "app/run_setup.hpp"
#include "app/skill_event_rows.hpp"
#include "app/trial_reason.hpp"
#include "bt/factory.hpp"
#include "bt/load_error.hpp"
#include "db/bt_observer.hpp"
#include "geometry/units.hpp"
#include "nodes/pose_ports.hpp"
#include "nodes/register_skills.hpp"
#include "sim/sim_robot.hpp"

namespace c2f::app::experiment {
namespace {

using geometry::m_to_mm;
using geometry::rad_to_deg;


/// Buffers the skills' events as database rows, with the ground truth of object 0 (the
/// protocol's scenes have one object to push).
class OutcomeRecorder final : public nodes::SkillEventSink, public bt::TransitionObserver {
 public:
  OutcomeRecorder(const sim::SimRobot& robot, TrialOutcome& outcome) : robot_(robot), outcome_(outcome) {}

  void on_transition(const bt::Transition& t) override { outcome_.transitions.push_back(db::to_row(t)); }

  void on_skill_event(const nodes::SkillEventRecord& e) override {
    if (std::optional<db::SkillEvent> row = rows_.row(e)) outcome_.skill_events.push_back(std::move(*row));
  }

  void on_localisation(const nodes::LocalisationRecord& l) override {
    db::Localisation row = localisation_row(l);
    const geometry::Pose2 truth = robot_.world().object_pose(0);
    const auto period = metric_symmetry(robot_.world().object_spec(0));
    if (period) row.estimate_theta_deg = rad_to_deg(l.estimate.theta_rad);
    row.truth = pose_mm(truth);
    if (auto e = geometry::symmetric_angle_error(l.estimate.theta_rad, truth.theta_rad, period)) {
      row.error_theta_deg = rad_to_deg(*e);
    }
    outcome_.localisations.push_back(std::move(row));
  }

  void on_push_sample(const nodes::PushSampleRecord& s) override {
    ++outcome_.result.pushes;
    outcome_.samples.push_back(sample_row(s, pose_mm(robot_.world().object_pose(0))));
  }

  /// Skills still running when the trial ended.
  void close_open_skills() {
    for (db::SkillEvent& row : rows_.close_open()) outcome_.skill_events.push_back(std::move(row));
  }

 private:
  const sim::SimRobot& robot_;
  TrialOutcome& outcome_;
  SkillEventRows rows_;
};

std::shared_ptr<nodes::SkillContext> make_context(sim::SimRobot& robot, const sim::Scene& scene,
                                                  const TrialSetup& setup) {
  auto context = std::make_shared<nodes::SkillContext>();
  context->robot = &robot;
  context->models_dir = setup.models_dir;
  context->workspace.x_min_m = scene.table.x_min_m;
  context->workspace.x_max_m = scene.table.x_max_m;
  context->workspace.y_min_m = scene.table.y_min_m;
  context->workspace.y_max_m = scene.table.y_max_m;
  context->workspace.radius_min_m = robot.arm().workspace().radius_min_m;
  context->workspace.radius_max_m = robot.arm().workspace().radius_max_m;
  return context;
}

/// Builds the tree and writes the blackboard; throws std::runtime_error for bad input.
bt::Tree load_tree(bt::Factory& factory, const TrialSetup& setup) {
  bt::Tree tree = [&] {
    try {
      return factory.create_tree_from_text(setup.tree_xml, setup.tree_source);
    } catch (const bt::LoadError& e) {
      throw std::runtime_error(e.what());
    }
  }();
  for (const auto& [key, value] : setup.blackboard) {
    try {
      tree.root_blackboard()->set_from_string(key, value);
    } catch (const std::exception& e) {
      throw std::runtime_error(fmt::format("blackboard {}={}: {}", key, value, e.what()));
    }
  }
  return tree;
}

std::optional<geometry::Pose2> blackboard_target(const bt::Blackboard& bb) {
  if (!bb.get_entry("target")) return std::nullopt;
  try {
    return bb.get<geometry::Pose2>("target");
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

/// What the database knows of a trial before it runs: its identity, the object's outline and
/// initial pose (ground truth, before any step), the target.
db::TrialInfo trial_info(const TrialSpec& spec, const sim::SimRobot& robot, const std::optional<geometry::Pose2>& target) {
  db::TrialInfo info;
  info.trial_index = spec.index;
  info.method = spec.method;
  info.object = spec.object;
  if (spec.method != "coarse") {
    info.position_index = spec.position_index;
    info.orientation_index = spec.orientation_index;
  }
  info.seed = static_cast<std::int64_t>(spec.seed);
  for (const auto& v : robot.world().object_spec(0).footprint_m) info.outline_mm.emplace_back(m_to_mm(v.x()), m_to_mm(v.y()));
  info.initial = pose_mm(robot.world().object_pose(0));
  if (target) info.target = pose_mm(*target);
  return info;
}

}  // namespace

TrialOutcome lost_trial(const TrialSpec& spec, const sim::Scene& scene, const TrialSetup& setup,
                        const std::string& reason) {
  TrialOutcome out;
  sim::SimRobot robot(scene, spec.seed);
  auto context = make_context(robot, scene, setup);
  bt::Factory factory;
  factory.set_clock(std::make_shared<bt::ManualClock>(robot.now_s()));
  nodes::register_skills(factory, context);
  bt::Tree tree = load_tree(factory, setup);
  out.info = trial_info(spec, robot, setup.has_target ? blackboard_target(*tree.root_blackboard()) : std::nullopt);
  out.result.status = db::TrialStatus::kFault;
  out.result.reason = reason;
  return out;
}

void check_trial_setup(const sim::Scene& scene, const TrialSetup& setup) {
  sim::SimRobot robot(scene, 1);
  auto context = make_context(robot, scene, setup);
  bt::Factory factory;
  factory.set_clock(std::make_shared<bt::ManualClock>(robot.now_s()));
  nodes::register_skills(factory, context);
  bt::Tree tree = load_tree(factory, setup);
  if (setup.has_target && !blackboard_target(*tree.root_blackboard())) {
    throw std::runtime_error(fmt::format("{}: no \"target\" pose \"x;y;theta\" on the blackboard (the scene's "
                                         "<Blackboard> or --set target=...)",
                                         setup.tree_source));
  }
}

TrialOutcome run_trial(const TrialSpec& spec, const sim::Scene& scene, const TrialSetup& setup) {
  const auto wall_start = std::chrono::steady_clock::now();
  TrialOutcome out;
  sim::SimRobot robot(scene, spec.seed);
  auto context = make_context(robot, scene, setup);
  OutcomeRecorder recorder(robot, out);
  context->events = &recorder;

  auto clock = std::make_shared<bt::ManualClock>(robot.now_s());
  bt::Factory factory;
  factory.set_clock(clock);
  nodes::register_skills(factory, context);
  bt::Tree tree = load_tree(factory, setup);
  tree.add_observer(std::shared_ptr<bt::TransitionObserver>(&recorder, [](bt::TransitionObserver*) {}));

  const sim::ObjectSpec& object = robot.world().object_spec(0);
  const std::optional<geometry::Pose2> target =
      setup.has_target ? blackboard_target(*tree.root_blackboard()) : std::nullopt;
  out.info = trial_info(spec, robot, target);

  ExecutorOptions options;
  options.tick_period_s = setup.tick_period_s;
  options.max_ticks = setup.max_ticks;
  Executor executor(tree, clock, options);
  executor.set_between_ticks([&robot](double period_s) { robot.advance(period_s); });
  ExecutionResult result;
  std::string error;
  try {
    result = executor.run();
  } catch (const std::exception& e) {
    error = fmt::format("error while ticking: {}", e.what());
    result = executor.progress();  // the ticks reached, for the fault's row
    result.status = bt::NodeStatus::kFailure;
  }
  recorder.close_open_skills();

  db::TrialResult& r = out.result;
  const ObjectMetrics metrics =
      object_metrics(robot.world().object_name(0), object, robot.world().object_pose(0), target, {});
  r.final_pose = pose_mm(metrics.final_pose);
  if (metrics.err_x_m) r.error_x_mm = m_to_mm(*metrics.err_x_m);
  if (metrics.err_y_m) r.error_y_mm = m_to_mm(*metrics.err_y_m);
  if (metrics.err_theta_rad) r.error_theta_deg = rad_to_deg(*metrics.err_theta_rad);
  const bool faulted = !error.empty() || !robot.fault().empty();
  const bool success = result.status == bt::NodeStatus::kSuccess && !faulted;
  r.status = success ? db::TrialStatus::kSuccess : faulted ? db::TrialStatus::kFault : db::TrialStatus::kFailure;
  if (!success) r.reason = trial_reason(error, robot.fault(), result, context->last_failure);
  r.sim_time_s = robot.now_s();
  r.ticks = result.ticks;
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return out;
}

}  // namespace c2f::app::experiment
