// A c2f with only the `db` subcommand, so the db CLI builds and is tested on its own (the full
// c2f links every module). Same exit-code mapping as src/app/main.cpp.
#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "app/registry.hpp"

int main(int argc, char** argv) {
  CLI::App app{"c2f (db subcommand only)"};
  app.require_subcommand(1);
  c2f::app::CommandContext context;
  c2f::app::add_db_command(app, context);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : c2f::app::kExitBadInput;
  }
  return context.exit_code;
}
