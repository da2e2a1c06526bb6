#include "app/node_factory.hpp"

#include "nodes/register_skills.hpp"

namespace c2f::app {

std::unique_ptr<bt::Factory> make_node_factory(std::shared_ptr<bt::Clock> clock,
                                               std::shared_ptr<nodes::SkillContext> context) {
  auto factory = std::make_unique<bt::Factory>();  // registers the built-ins
  if (clock) factory->set_clock(std::move(clock));
  nodes::register_skills(*factory, std::move(context));
  return factory;
}

}  // namespace c2f::app
