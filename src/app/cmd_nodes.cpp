// `c2f nodes [--xml | --markdown]`: every registered node type with its ports.
#include <fmt/format.h>

#include "app/node_factory.hpp"
#include "app/nodes_markdown.hpp"
#include "app/registry.hpp"

namespace c2f::app {
namespace {

void print_text(const bt::Factory& factory) {
  const bt::EnumRegistry& enums = *factory.enums();
  for (const auto& [id, m] : factory.manifests()) {
    std::string children;
    if (m.kind == bt::NodeKind::kControl) {
      children = m.max_children == static_cast<std::size_t>(-1) ? fmt::format(", {}+ children", m.min_children)
                 : m.min_children == m.max_children             ? fmt::format(", {} children", m.min_children)
                                                    : fmt::format(", {}..{} children", m.min_children, m.max_children);
    }
    fmt::print("{} ({}{}{})\n", id, bt::to_string(m.kind), children, m.builtin ? "" : ", project");
    if (!m.description.empty()) fmt::print("    {}\n", m.description);
    for (const auto& [name, port] : m.ports) {
      std::string line =
          fmt::format("    {:<6} {:<16} {}", bt::to_string(port.direction), name, port.type.name(&enums));
      if (port.default_value)
        line += fmt::format("  default \"{}\"", *port.default_value);
      else if (port.required())
        line += "  required";
      if (!port.description.empty()) line += "  " + port.description;
      fmt::print("{}\n", line);
    }
  }
}

}  // namespace

void add_nodes_command(CLI::App& app, CommandContext& context) {
  CLI::App* cmd = app.add_subcommand("nodes", "List every node type with its ports");
  auto xml = std::make_shared<bool>(false);
  auto builtins = std::make_shared<bool>(false);
  cmd->add_flag("--xml", *xml, "Write a <TreeNodesModel> document for Groot2");
  cmd->add_flag("--builtins", *builtins, "With --xml: include the built-in types Groot2 already knows");
  auto markdown = std::make_shared<bool>(false);
  cmd->add_flag("--markdown", *markdown, "Write the Markdown reference page (docs/nodes.md)")->excludes("--xml");
  cmd->callback([xml, builtins, markdown, &context] {
    const auto factory = make_node_factory();
    if (*markdown) {
      fmt::print("{}", nodes_markdown(*factory));
    } else if (*xml) {
      fmt::print("{}", bt::tree_nodes_model_xml(*factory, *builtins));
    } else {
      print_text(*factory);
    }
    context.exit_code = kExitSuccess;
  });
}

}  // namespace c2f::app
