#include "app/node_factory.hpp"

namespace c2f::app {

std::unique_ptr<bt::Factory> make_node_factory(std::shared_ptr<bt::Clock> clock) {
  auto factory = std::make_unique<bt::Factory>();  // registers the built-ins
  if (clock) factory->set_clock(std::move(clock));
  // Skill nodes (nodes/) register here once that module exists.
  return factory;
}

}  // namespace c2f::app
