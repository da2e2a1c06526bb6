#pragma once
// Registers every skill with a factory. The skills share `context` (robot, event sink,
// workspace); with no robot in it they still load and validate, and fail when ticked.
#include <memory>

#include "bt/factory.hpp"
#include "nodes/skill_context.hpp"

namespace c2f::nodes {

/// Registers CoarseReach, InitialPushPose, PushStage1, PushStage2, Relocalise, PushStage3,
/// SingleStagePush, MoveTo, Retract and ObjectAtPose. Throws std::logic_error if any is
/// already registered.
void register_skills(bt::Factory& factory, std::shared_ptr<SkillContext> context);

}  // namespace c2f::nodes
