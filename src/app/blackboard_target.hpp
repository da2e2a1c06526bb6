#pragma once
// Where a trial's target pose comes from: the root blackboard, written by the scene's <Target>
// and <Blackboard> entries and by --set. The one lookup every backend and the harness use.
#include <cstddef>
#include <optional>
#include <string>

#include "bt/blackboard.hpp"
#include "geometry/pose.hpp"

namespace c2f::app {

/// The target of the object named `name` among `object_count`: the entry "<name>_target", else
/// "target" when there is one object (an empty `name` asks for "target" alone). Nullopt when
/// neither is set or holds a pose.
std::optional<geometry::Pose2> object_target(const bt::Blackboard& blackboard, const std::string& name,
                                             std::size_t object_count = 1);

}  // namespace c2f::app
