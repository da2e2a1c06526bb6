#include "app/blackboard_target.hpp"

#include <exception>

#include "nodes/pose_ports.hpp"  // the text form "x;y;theta" of a Pose2 entry written as a string

namespace c2f::app {

std::optional<geometry::Pose2> object_target(const bt::Blackboard& bb, const std::string& name,
                                             std::size_t object_count) {
  const std::string own = name.empty() ? std::string() : name + "_target";
  for (const std::string& key : {own, object_count == 1 ? std::string("target") : std::string()}) {
    if (key.empty() || !bb.get_entry(key)) continue;
    try {
      if (auto p = bb.get<geometry::Pose2>(key)) return p;
    } catch (const std::exception&) {
    }
  }
  return std::nullopt;
}

}  // namespace c2f::app
