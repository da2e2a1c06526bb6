#include "app/trial_session.hpp"

#include <fmt/format.h>

#include "app/node_factory.hpp"

namespace c2f::app {

TrialSession::TrialSession(robot::Robot& robot, const nodes::SkillWorkspace& workspace, nodes::SkillEventSink* events,
                           std::string models_dir)
    : context_(std::make_shared<nodes::SkillContext>()), clock_(std::make_shared<bt::ManualClock>(robot.now_s())) {
  context_->robot = &robot;
  context_->events = events;
  context_->workspace = workspace;
  context_->models_dir = std::move(models_dir);
  factory_ = make_node_factory(clock_, context_);
}

SessionResult TrialSession::run(const ExecutorOptions& options, const BetweenTicksHook& between_ticks,
                                const std::string& source, const MonitorOptions* monitor) {
  Executor executor(tree(), clock_, options);
  executor.set_between_ticks(between_ticks);
  std::optional<RunMonitor> served;
  if (monitor != nullptr) served.emplace(*monitor, tree(), *factory_, executor);
  SessionResult out;
  const auto stopped = [&] {
    out.execution = executor.progress();  // the ticks reached, for the fault's row and --json
    out.execution.status = bt::NodeStatus::kFailure;
  };
  try {
    out.execution = executor.run();
  } catch (const RobotStop& stop) {
    out.stop_reason = stop.reason;
    stopped();
  } catch (const std::exception& e) {
    out.error = fmt::format("{}error while ticking: {}", source.empty() ? "" : source + ": ", e.what());
    stopped();
  }
  return out;
}

}  // namespace c2f::app
