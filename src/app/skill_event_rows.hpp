#pragma once
// The database rows of the skills' reports (nodes/skill_events.hpp), as the `c2f run` backends
// (sim, mg400) log them. Only what every backend knows goes in; each backend adds what it alone
// has (ground truth in simulation, the object's orientation where it is defined).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "db/records.hpp"
#include "nodes/skill_events.hpp"

namespace c2f::app {

/// Pairs each skill's "start" with its end. Not thread-safe; one per trial.
class SkillEventRows {
 public:
  /// A "start": remembers its time by node path and returns nullopt. Any other kind (success,
  /// failure, halted): the row, from the node's last start (the event's own time if it never
  /// started) to the event; stage 1..3 for PushStage1..3; result = the kind. Seconds in, seconds out.
  std::optional<db::SkillEvent> row(const nodes::SkillEventRecord& event);
  /// Rows for the skills started and not ended (the trial stopped under them): result
  /// "running", skill = the last element of the path, no end time. Forgets them.
  std::vector<db::SkillEvent> close_open();

 private:
  std::map<std::string, double> start_time_s_;
};

/// The row of a localisation without ground truth or orientation: time, kind ("check", from
/// ObjectAtPose, is a relocalisation), the estimated position in mm (table frame).
db::Localisation localisation_row(const nodes::LocalisationRecord& localisation);

/// The row of a pushing sample with the object's pose `object_mm` (ground truth in sim, the
/// skills' estimate on a real cell): end effector and, when in contact, the contact in mm and
/// degrees (NULL otherwise).
db::Sample sample_row(const nodes::PushSampleRecord& sample, const db::PlanarPoseMm& object_mm);

}  // namespace c2f::app
