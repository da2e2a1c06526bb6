#include "app/run_monitor.hpp"

#include <fmt/format.h>

#include <charconv>

#include "app/sim_backend.hpp"
#include "groot/server.hpp"

namespace c2f::app {

void add_monitor_options(CLI::App& cmd, MonitorOptions& o) {
  cmd.add_flag("--realtime", o.realtime, "Pace the ticks to the wall clock (any backend)");
  o.groot_option = cmd.add_option("--groot", o.groot,
                                  "Serve Groot2's live monitor on PORT (default 1667) and PORT+1 while the tree runs; "
                                  "implies --realtime")
                       ->expected(0, 1);
  cmd.add_option("--groot-bind", o.groot_bind, "Address --groot listens on (beyond loopback: a warning)")
      ->capture_default_str();
}

std::optional<std::uint16_t> groot_port(const MonitorOptions& o) {
  if (o.groot_option == nullptr || o.groot_option->count() == 0) return std::nullopt;
  if (o.groot.empty() || o.groot.front().empty()) return std::uint16_t{1667};
  const std::string& text = o.groot.front();
  unsigned port = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), port);
  if (ec != std::errc() || end != text.data() + text.size() || port < 1 || port > 65534) {
    throw SimBadInput{
        fmt::format("--groot '{}': expected a port number 1..65534 (the publisher takes the next one)", text)};
  }
  return static_cast<std::uint16_t>(port);
}

RunMonitor::RunMonitor(const MonitorOptions& o, bt::Tree& tree, const bt::Factory& factory, Executor& executor) {
  const std::optional<std::uint16_t> port = groot_port(o);
  if (port) {
    if (!groot::is_loopback(o.groot_bind)) {
      fmt::print(stderr,
                 "warning: --groot-bind {}: Groot2's monitor is reachable beyond this machine; anyone who can reach "
                 "{}:{} can read the tree and its blackboard\n",
                 o.groot_bind, o.groot_bind, *port);
    }
    try {
      server_ = std::make_unique<groot::Server>(tree, factory, groot::ServerOptions{*port, o.groot_bind});
    } catch (const groot::ServerError& e) {
      throw SimBadInput{fmt::format("--groot: {}", e.what())};
    }
    fmt::print(stderr, "groot: serving {} (publisher {})\n", server_->request_endpoint(),
               server_->publisher_endpoint());
    executor.set_wait(
        [server = server_.get()](std::chrono::steady_clock::time_point due) { server->serve_until(due); });
  }
  executor.set_realtime(o.realtime || port.has_value());
}

RunMonitor::~RunMonitor() = default;

}  // namespace c2f::app
