// The c2f command line: subcommands are registered here and implemented in cmd_*.cpp.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "app/commands.hpp"
#include "app/registry.hpp"

int main(int argc, char** argv) {
  CLI::App app{"c2f: behaviour-tree orchestration of coarse-to-fine robotic pushing"};
  app.require_subcommand(1);
  c2f::app::CommandContext context;
  c2f::app::register_all_commands(app, context);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : c2f::app::kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "c2f: %s\n", e.what());
    return c2f::app::kExitBadInput;
  }
  return context.exit_code;
}
