#include "nodes/push_planning.hpp"

#include <algorithm>
#include <stdexcept>

namespace c2f::nodes {

control::PushPlanParams push_plan_params(const robot::TactileCalibration& calib, double push_height_m,
                                         double object_height_m) {
  control::PushPlanParams params;
  params.sensor_height_m = push_height_m;
  params.safe_height_m = std::max(0.15, object_height_m + 0.1);
  params.dome_radius_m = calib.dome_radius_m;
  params.p_FlangeSensor_m = calib.p_FlangeDomeCentre_m;
  return params;
}

ReachablePlan first_reachable_plan(const geometry::Pose4& X_TableFlange, const geometry::Pose2& object,
                                   const control::Footprint& footprint, const std::vector<double>& directions,
                                   const control::PushPlanParams& params, const SkillWorkspace& workspace) {
  if (directions.empty()) throw std::invalid_argument("first_reachable_plan: no push direction");
  for (double d : directions) {
    for (double standoff_scale : {1.0, 0.5, 0.2}) {
      control::PushPlanParams p = params;
      p.standoff_m *= standoff_scale;
      ReachablePlan candidate{control::plan_push(X_TableFlange, object, footprint, d, p), d};
      if (!workspace.reaches(candidate.plan.contact_pose)) break;
      if (workspace.reaches(candidate.plan.pre_contact_pose)) return candidate;
    }
  }
  return {control::plan_push(X_TableFlange, object, footprint, directions.front(), params), directions.front()};
}

}  // namespace c2f::nodes
