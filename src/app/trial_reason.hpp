#pragma once
// Why a trial did not succeed, in one sentence for --json, the run report and the database.
#include <string>

#include "app/executor.hpp"

namespace c2f::app {

/// The reason of a trial that ended with `result`: the error raised while ticking, if any;
/// else a robot fault, named by the skill it stopped when one did ("PushStage2: robot fault:
/// object 'octagon' left the table ..."; `last_failure` is SkillContext::last_failure); else the
/// failing skill's reason, or the tick limit. Empty for a success.
std::string trial_reason(const std::string& error, const std::string& robot_fault, const ExecutionResult& result,
                         const std::string& last_failure);

}  // namespace c2f::app
