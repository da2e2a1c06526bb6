#pragma once
// What a simulated `c2f run` (and `c2f demo`) reports after the tree stopped: the outcome and
// each object's ground-truth metrics, printed as one JSON object (--json, keys in
// docs/running.md) or as a few lines for a person.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/trial_metrics.hpp"
#include "bt/blackboard.hpp"
#include "db/records.hpp"
#include "sim/scene.hpp"
#include "sim/sim_robot.hpp"

namespace c2f::app {

struct SimTrialReport {
  db::TrialStatus status = db::TrialStatus::kSuccess;
  std::string reason;  ///< empty for a success
  std::int64_t ticks = 0;
  double sim_time_s = 0, wall_time_s = 0;
  std::string realism;
  std::vector<ObjectMetrics> metrics;                ///< one per object, scene order
  std::vector<std::optional<std::string>> moved_by;  ///< per object (SimRecorder::moved_by)
};

/// Each object's final pose against its target on `blackboard` and the scene's boxes.
std::vector<ObjectMetrics> final_metrics(const sim::SimRobot& robot, const sim::Scene& scene,
                                         const bt::Blackboard& blackboard);

/// "SUCCESS", "FAILURE" or "FAULT" (the pictures' captions).
std::string status_word(db::TrialStatus status);

/// One line of JSON on stdout: status (SUCCESS or FAILURE), ticks, times, realism, objects, reason.
void print_sim_json(const SimTrialReport& report);
/// The outcome line, the reason of a failure, one line per object.
void print_sim_text(const SimTrialReport& report);

}  // namespace c2f::app
