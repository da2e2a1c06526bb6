#pragma once
// How a trial ended and why it did not succeed, in one sentence for --json, the run report and
// the database: the same rules for every backend and the experiment harness.
#include <string>

#include "app/executor.hpp"
#include "db/records.hpp"

namespace c2f::app {

/// The reason of a trial that ended with `result`: the error raised while ticking, if any;
/// else a robot fault, named by the skill it stopped when one did ("PushStage2: robot fault:
/// object 'octagon' left the table ..."; `last_failure` is SkillContext::last_failure); else the
/// failing skill's reason, or the tick limit. Empty for a success.
std::string trial_reason(const std::string& error, const std::string& robot_fault, const ExecutionResult& result,
                         const std::string& last_failure);

/// The trial's status: success when the root returned SUCCESS with no error while ticking and
/// no robot fault; fault when ticking threw (`error` not empty) or the robot reported a fault;
/// failure otherwise (the tree returned FAILURE or was still RUNNING at the tick limit).
db::TrialStatus trial_status(const ExecutionResult& result, const std::string& error, const std::string& robot_fault);

}  // namespace c2f::app
