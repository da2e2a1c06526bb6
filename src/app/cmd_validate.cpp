// `c2f validate FILE...`: loads each file and reports every error as "file:line: message".
// `c2f validate TREE --scene SCENE [--set KEY=VALUE]...`: also checks the pair before anything
// moves (app/task_validation.hpp): blackboard keys, object placement, reachable targets.
#include <fmt/format.h>
#include <tinyxml2.h>

#include <optional>
#include <string>
#include <vector>

#include "app/node_factory.hpp"
#include "app/registry.hpp"
#include "app/task_validation.hpp"
#include "bt/load_error.hpp"
#include "sim/input_error.hpp"
#include "sim/scene.hpp"

namespace c2f::app {
namespace {

/// Documents whose root element is not <root>: scenes (<Scene>) and the object catalogue
/// (<Objects>) go to the simulator's loader. Returns the error messages.
std::vector<std::string> validate_other_document(const std::string& path, const tinyxml2::XMLElement& root) {
  const std::string_view name = root.Name();
  if (name == "Scene" || name == "Objects") {
    try {
      sim::validate_file(path);
    } catch (const sim::InputError& e) {
      return {e.what()};
    }
    return {};
  }
  return {
      fmt::format("{}:{}: unknown document <{}>: expected a behaviour tree (<root BTCPP_format=\"4\">), "
                  "a scene (<Scene>) or an object catalogue (<Objects>)",
                  path, root.GetLineNum(), root.Name())};
}

/// The error messages of one file; empty when it loads.
std::vector<std::string> validate_file(const std::string& path, const bt::Factory& factory) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) == tinyxml2::XML_SUCCESS && doc.RootElement() != nullptr &&
      std::string_view(doc.RootElement()->Name()) != "root") {
    return validate_other_document(path, *doc.RootElement());
  }
  // Malformed, empty or unreadable files get the tree loader's message, which names the line.
  try {
    factory.create_tree_from_file(path);
  } catch (const bt::LoadError& e) {
    return {e.what()};
  }
  return {};
}

/// `c2f validate TREE --scene SCENE [--set ...]`: the exit code.
int validate_task_files(const std::vector<std::string>& files, const std::string& scene_file,
                        const std::vector<std::string>& set_texts, bool quiet) {
  if (files.size() != 1) {
    fmt::print(stderr, "validate --scene/--set: give exactly one behaviour tree (got {} files)\n", files.size());
    return kExitBadInput;
  }
  std::vector<std::pair<std::string, std::string>> sets;
  for (const std::string& s : set_texts) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      fmt::print(stderr, "--set '{}': expected KEY=VALUE\n", s);
      return kExitBadInput;
    }
    sets.emplace_back(s.substr(0, eq), s.substr(eq + 1));
  }
  std::optional<sim::Scene> scene;
  if (!scene_file.empty()) {
    try {
      scene = sim::load_scene(scene_file);
    } catch (const sim::InputError& e) {
      fmt::print(stderr, "{}\n", e.what());
      return kExitBadInput;
    }
  }
  const std::vector<std::string> problems = task_problem_lines(files.front(), scene ? &*scene : nullptr, sets);
  for (const std::string& p : problems) fmt::print(stderr, "{}\n", p);
  if (problems.empty() && !quiet)
    fmt::print("{}{}: OK\n", files.front(), scene_file.empty() ? "" : " with " + scene_file);
  return problems.empty() ? kExitSuccess : kExitBadInput;
}

}  // namespace

void add_validate_command(CLI::App& app, CommandContext& context) {
  CLI::App* cmd =
      app.add_subcommand("validate",
                         "Check tree, scene and catalogue files: exit 0 when all load, else 2 with file:line messages");
  auto files = std::make_shared<std::vector<std::string>>();
  auto quiet = std::make_shared<bool>(false);
  cmd->add_option("files", *files, "Behaviour-tree, scene or catalogue XML files")->required();
  auto scene_file = std::make_shared<std::string>();
  auto sets = std::make_shared<std::vector<std::string>>();
  cmd->add_flag("-q,--quiet", *quiet, "Print only errors");
  cmd->add_option("--scene", *scene_file,
                  "Check one tree with this scene: keys, objects on the table and apart, reachable targets");
  cmd->add_option("--set", *sets, "KEY=VALUE: a root blackboard entry the run would get (with --scene)");
  cmd->callback([files, quiet, scene_file, sets, &context] {
    if (!scene_file->empty() || !sets->empty()) {
      context.exit_code = validate_task_files(*files, *scene_file, *sets, *quiet);
      return;
    }
    const auto factory = make_node_factory();
    int failed = 0;
    for (const std::string& path : *files) {
      const std::vector<std::string> errors = validate_file(path, *factory);
      for (const std::string& e : errors) fmt::print(stderr, "{}\n", e);
      if (errors.empty() && !*quiet) fmt::print("{}: OK\n", path);
      if (!errors.empty()) ++failed;
    }
    context.exit_code = failed == 0 ? kExitSuccess : kExitBadInput;
  });
}

}  // namespace c2f::app
