// `c2f validate FILE...`: loads each file and reports every error as "file:line: message".
#include <fmt/format.h>
#include <tinyxml2.h>

#include <string>
#include <vector>

#include "app/node_factory.hpp"
#include "app/registry.hpp"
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
  return {fmt::format("{}:{}: unknown document <{}>: expected a behaviour tree (<root BTCPP_format=\"4\">), "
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

}  // namespace

void add_validate_command(CLI::App& app, CommandContext& context) {
  CLI::App* cmd = app.add_subcommand("validate", "Check tree, scene and catalogue files: exit 0 when all load, else 2 with file:line messages");
  auto files = std::make_shared<std::vector<std::string>>();
  auto quiet = std::make_shared<bool>(false);
  cmd->add_option("files", *files, "Behaviour-tree, scene or catalogue XML files")->required();
  cmd->add_flag("-q,--quiet", *quiet, "Print only errors");
  cmd->callback([files, quiet, &context] {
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
