#include "app/experiment/methods.hpp"

#include "app/sim_backend.hpp"

namespace c2f::app::experiment {

const std::vector<std::string>& fine_methods() {
  static const std::vector<std::string> methods{"single", "vision", "multi"};
  return methods;
}

std::string default_vision_tree_file() { return find_data_file("trees/vision_only.xml"); }

std::string method_tree_file(const ExperimentOptions& o, const std::string& method) {
  if (method == "single") return o.single_tree_file;
  if (method == "vision") return o.vision_tree_file;
  return o.tree_file;
}

}  // namespace c2f::app::experiment
