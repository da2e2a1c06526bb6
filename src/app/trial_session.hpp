#pragma once
// One trial's engine side, put together the same way by every backend that runs a tree against a
// robot (`c2f run --backend sim | mg400`, `c2f demo`, each trial of `c2f experiment`): the skills'
// context on the backend's robot, a manual clock that starts at the robot's time, the factory
// with every node type (app/node_factory.hpp), the tree, and the tick loop with its outcome.
// The backend supplies the robot, the workspace, the sink of the skills' reports and what
// happens between two ticks (the simulator steps its world; the MG400 waits for the wall clock
// and watches for faults); it reads the ground truth and writes the trial row itself.
#include <memory>
#include <optional>
#include <string>

#include "app/executor.hpp"
#include "app/run_monitor.hpp"
#include "bt/factory.hpp"
#include "bt/tree.hpp"
#include "nodes/skill_context.hpp"
#include "robot/robot.hpp"

namespace c2f::app {

/// Thrown by a between-ticks hook to stop the loop because the robot reported a fault (not an
/// error of the tree): the session records `reason` as SessionResult::stop_reason.
struct RobotStop {
  std::string reason;
};

/// How a session's tick loop ended.
struct SessionResult {
  /// The loop's result; after a throw, how far it got (Executor::progress) with status FAILURE.
  ExecutionResult execution;
  /// "SOURCE: error while ticking: WHAT" when a node or the hook threw a std::exception.
  std::string error;
  /// The reason of a RobotStop thrown by the hook.
  std::string stop_reason;
};

class TrialSession {
 public:
  /// `robot` and `events` (may be null) are not owned and must outlive the session.
  TrialSession(robot::Robot& robot, const nodes::SkillWorkspace& workspace, nodes::SkillEventSink* events,
               std::string models_dir);
  TrialSession(const TrialSession&) = delete;
  TrialSession& operator=(const TrialSession&) = delete;

  /// The factory the tree must be built with (its nodes use the session's clock and context).
  bt::Factory& factory() { return *factory_; }
  nodes::SkillContext& context() { return *context_; }
  const std::shared_ptr<bt::ManualClock>& clock() const { return clock_; }

  /// Installs the tree, built with factory(); before run().
  void set_tree(bt::Tree tree) { tree_.emplace(std::move(tree)); }
  /// Precondition: set_tree() was called.
  bt::Tree& tree() { return *tree_; }

  /// Ticks the tree with `options` until it stops RUNNING or the budget is spent, calling
  /// `between_ticks` between ticks (app/executor.hpp), serving `monitor` (--realtime, --groot)
  /// when given. Never throws for what happens while ticking: an exception from a node or the
  /// hook ends the loop as SessionResult::error (prefixed with `source` when not empty), a
  /// RobotStop as stop_reason. Throws SimBadInput when the monitor's port is bad or taken.
  SessionResult run(const ExecutorOptions& options, const BetweenTicksHook& between_ticks, const std::string& source,
                    const MonitorOptions* monitor = nullptr);

 private:
  std::shared_ptr<nodes::SkillContext> context_;
  std::shared_ptr<bt::ManualClock> clock_;
  std::unique_ptr<bt::Factory> factory_;
  std::optional<bt::Tree> tree_;
};

}  // namespace c2f::app
