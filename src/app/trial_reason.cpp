#include "app/trial_reason.hpp"

#include <fmt/format.h>

namespace c2f::app {

std::string trial_reason(const std::string& error, const std::string& robot_fault, const ExecutionResult& result,
                         const std::string& last_failure) {
  if (!error.empty()) return error;
  if (!robot_fault.empty()) {
    // A skill that saw the fault reports it as "<Skill>: robot fault: <fault>".
    if (last_failure.find("robot fault: " + robot_fault) != std::string::npos) return last_failure;
    return "fault: " + robot_fault;
  }
  if (result.status == bt::NodeStatus::kSuccess) return {};
  if (result.hit_tick_limit) return fmt::format("still RUNNING after {} ticks", result.ticks);
  return last_failure.empty() ? "the tree returned FAILURE" : last_failure;
}

db::TrialStatus trial_status(const ExecutionResult& result, const std::string& error, const std::string& robot_fault) {
  if (!error.empty() || !robot_fault.empty()) return db::TrialStatus::kFault;
  return result.status == bt::NodeStatus::kSuccess ? db::TrialStatus::kSuccess : db::TrialStatus::kFailure;
}

}  // namespace c2f::app
