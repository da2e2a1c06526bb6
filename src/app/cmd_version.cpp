// `c2f --version` and `c2f version`: the project version from CMake (C2F_VERSION).
#include <fmt/format.h>

#include "app/registry.hpp"

#ifndef C2F_VERSION
#error "C2F_VERSION must be defined by the build (src/app/CMakeLists.txt)"
#endif

namespace c2f::app {

void add_version_command(CLI::App& app, CommandContext& /*context*/) {
  app.set_version_flag("--version", std::string("c2f ") + C2F_VERSION, "Print the version and exit");
  CLI::App* cmd = app.add_subcommand("version", "Print the version");
  cmd->callback([] { fmt::print("c2f {}\n", C2F_VERSION); });
}

}  // namespace c2f::app
