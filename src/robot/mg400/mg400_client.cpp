#include "robot/mg400/mg400_client.hpp"

#include <fmt/format.h>

#include <strings.h>

#include <algorithm>
#include <vector>

namespace c2f::robot::mg400 {

Mg400Client::Mg400Client(Mg400Endpoint endpoint, ClientTimeouts timeouts)
    : endpoint_(std::move(endpoint)), timeouts_(timeouts) {
  dashboard_ = TcpConnection::connect(endpoint_.host, endpoint_.dashboard_port, timeouts_.connect);
  motion_ = TcpConnection::connect(endpoint_.host, endpoint_.motion_port, timeouts_.connect);
  feedback_ = TcpConnection::connect(endpoint_.host, endpoint_.feedback_port, timeouts_.connect);
  feedback_thread_ = std::thread([this] { feedback_loop(); });
}

Mg400Client::~Mg400Client() { close(); }

void Mg400Client::close() {
  stop_ = true;
  if (feedback_thread_.joinable()) feedback_thread_.join();
  {
    std::lock_guard lock(dashboard_mutex_);
    dashboard_.close();
  }
  {
    std::lock_guard lock(motion_mutex_);
    motion_.close();
  }
  feedback_.close();
}

Reply Mg400Client::request(TcpConnection& connection, std::timed_mutex& mutex, const std::string& command,
                           std::chrono::milliseconds timeout) {
  std::lock_guard lock(mutex);
  if (!connection.is_open()) throw ConnectionError(fmt::format("{}: not connected", command), false);
  Reply reply;
  try {
    connection.send_all(command, timeout);
    const std::string text = connection.read_until(';', timeout);
    reply = parse_reply(text);
    const std::string sent = command_name(command);
    const std::string echoed = command_name(reply.echo);
    if (::strcasecmp(sent.c_str(), echoed.c_str()) != 0) {
      throw ProtocolError(
          fmt::format("reply to {} on {} echoes '{}' instead", command, connection.endpoint(), reply.echo));
    }
  } catch (const ConnectionError& e) {
    connection.close();  // a late or partial reply would be read as the next command's
    throw ConnectionError(fmt::format("{}: {}", command, e.what()), e.timed_out());
  } catch (const ProtocolError& e) {
    connection.close();
    throw ProtocolError(fmt::format("{} on {}: {}", command, connection.endpoint(), e.what()));
  }
  if (!reply.ok()) {
    throw CommandError(fmt::format("{} refused by the controller: {}", command, error_message(reply.error_id)),
                       reply.error_id);
  }
  return reply;
}

Reply Mg400Client::dashboard(const std::string& command) {
  return request(dashboard_, dashboard_mutex_, command, timeouts_.reply);
}

Reply Mg400Client::motion(const std::string& command, std::optional<std::chrono::milliseconds> timeout) {
  return request(motion_, motion_mutex_, command, timeout.value_or(timeouts_.reply));
}

long long Mg400Client::robot_mode() {
  const Reply reply = dashboard("RobotMode()");
  const std::vector<double> v = reply.numbers();
  if (v.size() != 1 || v[0] != static_cast<double>(static_cast<long long>(v[0]))) {
    throw ProtocolError(fmt::format("RobotMode() reply '{}': expected one integer", reply.echo));
  }
  return static_cast<long long>(v[0]);
}

std::array<double, 4> Mg400Client::get_pose() {
  const Reply reply = dashboard("GetPose()");
  const std::vector<double> v = reply.numbers();
  // Controllers report {x,y,z,r}; some firmware pads to six values (x,y,z,r,0,0).
  if (v.size() != 4 && v.size() != 6) {
    throw ProtocolError(fmt::format("GetPose() reply has {} values, expected 4 (x,y,z,r)", v.size()));
  }
  return {v[0], v[1], v[2], v[3]};
}

std::string Mg400Client::dashboard_raw(const std::string& command) {
  std::lock_guard lock(dashboard_mutex_);
  if (!dashboard_.is_open()) throw ConnectionError(fmt::format("{}: not connected", command), false);
  try {
    dashboard_.send_all(command, timeouts_.reply);
    return dashboard_.read_until(';', timeouts_.reply);
  } catch (const ConnectionError& e) {
    dashboard_.close();
    throw ConnectionError(fmt::format("{}: {}", command, e.what()), e.timed_out());
  }
}

AlarmReport Mg400Client::get_error_ids() { return parse_error_id_reply(dashboard_raw("GetErrorID()")); }

std::optional<FeedbackSample> Mg400Client::latest_feedback() const {
  std::lock_guard lock(feedback_mutex_);
  return latest_;
}

std::string Mg400Client::feedback_error() const {
  std::lock_guard lock(feedback_mutex_);
  return feedback_error_;
}

std::string Mg400Client::probe_connections() {
  const auto probe = [](TcpConnection& c, std::timed_mutex& m, const char* name) -> std::string {
    std::unique_lock lock(m, std::try_to_lock);
    if (!lock.owns_lock()) return {};
    if (!c.is_open()) return fmt::format("{} connection is closed", name);
    if (c.peer_closed()) return fmt::format("{} connection ({}) closed by the controller", name, c.endpoint());
    return {};
  };
  if (std::string why = probe(dashboard_, dashboard_mutex_, "dashboard"); !why.empty()) return why;
  return probe(motion_, motion_mutex_, "motion");
}

std::string Mg400Client::send_stop(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  const std::string command = "ResetRobot()";
  std::string first_failure;
  {
    std::unique_lock lock(dashboard_mutex_, std::defer_lock);
    if (lock.try_lock_for(timeout / 2)) {
      try {
        if (!dashboard_.is_open()) throw ConnectionError("dashboard connection is closed", false);
        dashboard_.send_all(command, timeout / 2);
        const Reply reply = parse_reply(dashboard_.read_until(';', timeout / 2));
        if (reply.ok()) return {};
        first_failure = fmt::format("{} refused: {}", command, error_message(reply.error_id));
      } catch (const std::exception& e) {
        first_failure = e.what();
        dashboard_.close();  // its state is unknown now; never reuse it
      }
    } else {
      first_failure = "dashboard busy";
    }
  }
  try {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    const auto budget = std::max(left, std::chrono::milliseconds(50));
    TcpConnection fresh = TcpConnection::connect(endpoint_.host, endpoint_.dashboard_port, budget);
    fresh.send_all(command, budget);
    const Reply reply = parse_reply(fresh.read_until(';', budget));
    if (reply.ok()) return {};
    return fmt::format("{}; then on a new connection: refused: {}", first_failure, error_message(reply.error_id));
  } catch (const std::exception& e) {
    return fmt::format("{}; then on a new connection: {}", first_failure, e.what());
  }
}

void Mg400Client::feedback_loop() {
  std::vector<std::uint8_t> buffer(kFeedbackPacketBytes);
  std::size_t filled = 0;
  std::uint64_t sequence = 0;
  const auto set_error = [this](std::string why) {
    std::lock_guard lock(feedback_mutex_);
    if (feedback_error_.empty()) feedback_error_ = std::move(why);
  };
  while (!stop_) {
    try {
      const std::size_t n = feedback_.read_some(std::span(buffer).subspan(filled), std::chrono::milliseconds(10));
      filled += n;
      partial_bytes_ = filled == kFeedbackPacketBytes ? 0 : filled;
      if (filled < kFeedbackPacketBytes) continue;
      filled = 0;
      FeedbackSample sample{parse_feedback(buffer), std::chrono::steady_clock::now(), ++sequence};
      std::lock_guard lock(feedback_mutex_);
      latest_ = sample;
    } catch (const ConnectionError& e) {
      set_error(filled > 0 ? fmt::format("feedback {} (short packet: {} of {} bytes received)", e.what(), filled,
                                         kFeedbackPacketBytes)
                           : fmt::format("feedback {}", e.what()));
      return;
    } catch (const ProtocolError& e) {
      set_error(fmt::format("feedback port {}: {}", feedback_.endpoint(), e.what()));
      return;
    }
  }
}

}  // namespace c2f::robot::mg400
