#pragma once
// The factory every command loads trees with: the one place where node types beyond the
// engine's built-ins (the skills of nodes/) get registered for the command line.
#include <memory>

#include "bt/factory.hpp"
#include "nodes/skill_context.hpp"

namespace c2f::app {

/// A factory with every node type the command line knows, using `clock` for its trees
/// (a SteadyClock when null) and `context` for its skills (null: the skills load and validate,
/// and fail at their first tick for want of a robot).
std::unique_ptr<bt::Factory> make_node_factory(std::shared_ptr<bt::Clock> clock = nullptr,
                                               std::shared_ptr<nodes::SkillContext> context = nullptr);

}  // namespace c2f::app
