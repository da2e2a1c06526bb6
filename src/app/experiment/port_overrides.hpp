#pragma once
// Ablations without editing trees: give a port a value on every node of a tree whose type
// declares that port and whose XML does not set it already (e.g. tactile="learned" on every
// pushing skill). Works on the tree file's own XML; trees pulled in by <include> are unchanged.
#include <string>
#include <utility>
#include <vector>

#include "bt/factory.hpp"

namespace c2f::app::experiment {

struct PortOverride {
  std::string port;   ///< e.g. "tactile"
  std::string value;  ///< e.g. "learned"
};

struct OverriddenTree {
  std::string xml;
  /// How many nodes took each override (same order as the overrides).
  std::vector<int> applied;
};

/// Rewrites `xml` (from `source_name`, for messages). Node types are looked up in `factory`:
/// compact elements (<PushStage1/>) and explicit ones (<Action ID="PushStage1"/>). Throws
/// std::runtime_error naming `source_name` for malformed XML.
OverriddenTree apply_port_overrides(const std::string& xml, const std::string& source_name, const bt::Factory& factory,
                                    const std::vector<PortOverride>& overrides);

}  // namespace c2f::app::experiment
