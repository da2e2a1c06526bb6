#pragma once
// The factory every command loads trees with: the one place where node types beyond the
// engine's built-ins (the skills of nodes/) get registered for the command line.
#include <memory>

#include "bt/factory.hpp"

namespace c2f::app {

/// A factory with every node type the command line knows, using `clock` for its trees
/// (a SteadyClock when null).
std::unique_ptr<bt::Factory> make_node_factory(std::shared_ptr<bt::Clock> clock = nullptr);

}  // namespace c2f::app
