#pragma once
// Planning a push for the skills: the plan parameters from the sensor's calibration, and the
// best push direction whose poses the arm can reach. Shared by InitialPushPose and the pushing
// stages that re-approach a face.
#include <vector>

#include "control/push_face.hpp"
#include "nodes/skill_context.hpp"
#include "robot/robot.hpp"

namespace c2f::nodes {

/// Plan parameters for the dome of `calib` at `push_height_m` (its centre above the table),
/// travelling 100 mm above an object `object_height_m` tall, and never below 150 mm.
control::PushPlanParams push_plan_params(const robot::TactileCalibration& calib, double push_height_m,
                                         double object_height_m);

struct ReachablePlan {
  control::PushPlan plan;
  double direction_rad = 0;
};

/// Of the pushes of `object` along `directions` (best first) from the arm's pose `X_TableFlange`,
/// the first whose contact and pre-contact poses `workspace` reaches; when none is, the first
/// (its approach then fails with the arm's reason). A direction whose contact pose is reached but
/// whose pre-contact pose is not (just inside the arm's inner reach) is first tried with the
/// standoff halved and then a fifth of it, before the next direction: a push along a side face
/// carries the object away from where the protocol wants it. Precondition: `directions` is not
/// empty.
ReachablePlan first_reachable_plan(const geometry::Pose4& X_TableFlange, const geometry::Pose2& object,
                                   const control::Footprint& footprint, const std::vector<double>& directions,
                                   const control::PushPlanParams& params, const SkillWorkspace& workspace);

}  // namespace c2f::nodes
