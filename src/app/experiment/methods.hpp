#pragma once
// The methods of `c2f experiment fine` and the tree each runs: "single" (the paper's baseline,
// trees/single_stage.xml), "vision" (the vision-only baseline of issue 19, trees/vision_only.xml:
// look, push straight toward the target, look again, no touch) and "multi" (the coarse-to-fine
// method, trees/push_to_pose.xml).
#include <string>
#include <vector>

#include "app/experiment/experiment.hpp"

namespace c2f::app::experiment {

/// Every method the fine protocol knows, in the order its table prints them.
const std::vector<std::string>& fine_methods();

/// The vision-only baseline's shipped tree (found like the other data files).
std::string default_vision_tree_file();

/// The tree file `method` runs under the options `o` (--tree, --single-tree, --vision-tree).
/// Precondition: `o` has its defaults filled in, `method` is one of fine_methods().
std::string method_tree_file(const ExperimentOptions& o, const std::string& method);

}  // namespace c2f::app::experiment
