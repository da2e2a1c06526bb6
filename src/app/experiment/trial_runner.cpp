#include "app/experiment/trial_runner.hpp"

#include <fmt/format.h>

#include <chrono>
#include <memory>
#include <stdexcept>

#include "app/blackboard_target.hpp"
#include "app/run_setup.hpp"
#include "app/sim_session.hpp"
#include "app/skill_event_rows.hpp"
#include "app/trial_metrics.hpp"
#include "app/trial_reason.hpp"
#include "app/trial_session.hpp"
#include "bt/load_error.hpp"
#include "db/bt_observer.hpp"
#include "sim/sim_robot.hpp"

namespace c2f::app::experiment {
namespace {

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
    outcome_.localisations.push_back(localisation_with_truth(l, robot_, 0));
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

/// A trial's robot and session, the tree loaded and its blackboard written; throws
/// std::runtime_error for bad input.
struct SimTrial {
  SimTrial(const sim::Scene& scene, std::uint64_t seed, const TrialSetup& setup, nodes::SkillEventSink* events)
      : robot(scene, seed), session(robot, sim_workspace(scene, robot), events, setup.models_dir) {
    session.set_tree([&] {
      try {
        return session.factory().create_tree_from_text(setup.tree_xml, setup.tree_source);
      } catch (const bt::LoadError& e) {
        throw std::runtime_error(e.what());
      }
    }());
    for (const auto& [key, value] : setup.blackboard) {
      try {
        session.tree().root_blackboard()->set_from_string(key, value);
      } catch (const std::exception& e) {
        throw std::runtime_error(fmt::format("blackboard {}={}: {}", key, value, e.what()));
      }
    }
  }
  /// The blackboard's "target" when the setup records errors against one.
  std::optional<geometry::Pose2> target(const TrialSetup& setup) {
    return setup.has_target ? object_target(*session.tree().root_blackboard(), "") : std::nullopt;
  }

  sim::SimRobot robot;
  TrialSession session;
};

/// What the database knows of a trial before it runs: its identity, the object's outline and
/// initial pose (ground truth, before any step), the target.
db::TrialInfo trial_info(const TrialSpec& spec, const sim::SimRobot& robot,
                         const std::optional<geometry::Pose2>& target) {
  db::TrialInfo info;
  info.trial_index = spec.index;
  info.method = spec.method;
  info.object = spec.object;
  if (spec.method != "coarse") {
    info.position_index = spec.position_index;
    info.orientation_index = spec.orientation_index;
  }
  info.seed = static_cast<std::int64_t>(spec.seed);
  info.outline_mm = outline_mm(robot.world().object_spec(0));
  info.initial = pose_mm(robot.world().object_pose(0));
  if (target) info.target = pose_mm(*target);
  return info;
}

}  // namespace

TrialOutcome lost_trial(const TrialSpec& spec, const sim::Scene& scene, const TrialSetup& setup,
                        const std::string& reason) {
  TrialOutcome out;
  SimTrial trial(scene, spec.seed, setup, nullptr);
  out.info = trial_info(spec, trial.robot, trial.target(setup));
  out.result.status = db::TrialStatus::kFault;
  out.result.reason = reason;
  return out;
}

void check_trial_setup(const sim::Scene& scene, const TrialSetup& setup) {
  SimTrial trial(scene, 1, setup, nullptr);
  if (setup.has_target && !trial.target(setup)) {
    throw std::runtime_error(
        fmt::format("{}: no \"target\" pose \"x;y;theta\" on the blackboard (the scene's "
                    "<Blackboard> or --set target=...)",
                    setup.tree_source));
  }
}

TrialOutcome run_trial(const TrialSpec& spec, const sim::Scene& scene, const TrialSetup& setup) {
  const auto wall_start = std::chrono::steady_clock::now();
  TrialOutcome out;
  std::optional<OutcomeRecorder> recorder;  // outlives the tree, which reports to it
  SimTrial trial(scene, spec.seed, setup, nullptr);
  sim::SimRobot& robot = trial.robot;
  recorder.emplace(robot, out);
  trial.session.context().events = &*recorder;
  trial.session.tree().add_observer(
      std::shared_ptr<bt::TransitionObserver>(&*recorder, [](bt::TransitionObserver*) {}));
  const std::optional<geometry::Pose2> target = trial.target(setup);
  out.info = trial_info(spec, robot, target);

  ExecutorOptions options;
  options.tick_period_s = setup.tick_period_s;
  options.max_ticks = setup.max_ticks;
  const SessionResult run = trial.session.run(
      options, [&robot](double period_s) { robot.advance(period_s); }, std::string());
  recorder->close_open_skills();

  db::TrialResult& r = out.result;
  set_pose_errors(r, object_metrics(robot.world().object_name(0), robot.world().object_spec(0),
                                    robot.world().object_pose(0), target, {}));
  r.status = trial_status(run.execution, run.error, robot.fault());
  if (r.status != db::TrialStatus::kSuccess) {
    r.reason = trial_reason(run.error, robot.fault(), run.execution, trial.session.context().last_failure);
  }
  r.sim_time_s = robot.now_s();
  r.ticks = run.execution.ticks;
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return out;
}

}  // namespace c2f::app::experiment
