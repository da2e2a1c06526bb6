#pragma once
// What `c2f run` adds to the tick loop of every backend (none, sim, mg400): `--realtime` paces
// the ticks to the wall clock, and `--groot [PORT]` serves Groot2's live monitor (docs/groot.md)
// between the ticks, which it paces too so a person can watch. `--groot-bind ADDRESS` listens
// beyond the loopback interface, with a warning.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/executor.hpp"
#include "bt/factory.hpp"
#include "bt/tree.hpp"

namespace c2f::groot {
class Server;
}

namespace c2f::app {

struct MonitorOptions {
  bool realtime = false;
  std::vector<std::string> groot;             ///< --groot [PORT]: empty or the port's text
  const CLI::Option* groot_option = nullptr;  ///< set by add_monitor_options: was --groot given?
  std::string groot_bind = "127.0.0.1";
};

/// Adds --realtime, --groot [PORT] (default 1667) and --groot-bind ADDRESS to `cmd`.
void add_monitor_options(CLI::App& cmd, MonitorOptions& options);

/// The port --groot asks for; nullopt without --groot. Throws SimBadInput for a bad port.
std::optional<std::uint16_t> groot_port(const MonitorOptions& options);

/// Paces `executor` and serves Groot2 on `tree` while alive (declare it after the tree and the
/// executor). Throws SimBadInput (app/sim_backend.hpp) when the port is bad or taken.
class RunMonitor {
 public:
  RunMonitor(const MonitorOptions& options, bt::Tree& tree, const bt::Factory& factory, Executor& executor);
  ~RunMonitor();
  RunMonitor(const RunMonitor&) = delete;
  RunMonitor& operator=(const RunMonitor&) = delete;

 private:
  std::unique_ptr<groot::Server> server_;
};

}  // namespace c2f::app
