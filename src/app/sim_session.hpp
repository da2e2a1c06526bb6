#pragma once
// What a simulated trial adds to its session (app/trial_session.hpp), the same for `c2f run
// --backend sim` and each trial of `c2f experiment`: the skills' workspace from the scene, and
// the ground truth (harness only, never the skills) in the trial's rows.
#include <cstddef>
#include <utility>
#include <vector>

#include "app/trial_metrics.hpp"
#include "db/records.hpp"
#include "nodes/skill_context.hpp"
#include "nodes/skill_events.hpp"
#include "sim/scene.hpp"
#include "sim/sim_robot.hpp"

namespace c2f::app {

/// The table of `scene` and the reach of `robot`'s arm.
nodes::SkillWorkspace sim_workspace(const sim::Scene& scene, const sim::SimRobot& robot);

/// Object `spec`'s footprint in mm, object frame (db::TrialInfo::outline_mm).
std::vector<std::pair<double, double>> outline_mm(const sim::ObjectSpec& spec);

/// The row of localisation `l` with the ground truth of object `object`: its true pose, the
/// estimate's orientation and its error where the object's symmetry defines them.
db::Localisation localisation_with_truth(const nodes::LocalisationRecord& l, const sim::SimRobot& robot,
                                         std::size_t object);

/// Writes the final pose and the errors of `metrics` (mm, degrees) into `result`.
void set_pose_errors(db::TrialResult& result, const ObjectMetrics& metrics);

}  // namespace c2f::app
