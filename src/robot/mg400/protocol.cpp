#include "robot/mg400/protocol.hpp"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cmath>

namespace c2f::robot::mg400 {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

/// Printable excerpt of a reply for error messages (control characters escaped, capped).
std::string quote(std::string_view s) {
  std::string out;
  for (char c : s.substr(0, 120)) {
    if (std::isprint(static_cast<unsigned char>(c))) {
      out += c;
    } else {
      out += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
    }
  }
  if (s.size() > 120) out += "...";
  return "'" + out + "'";
}

[[noreturn]] void fail(std::string_view reply, std::string_view what) {
  throw ProtocolError(fmt::format("malformed reply {}: {}", quote(reply), what));
}

bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

}  // namespace

std::vector<double> Reply::numbers() const {
  std::vector<double> out;
  out.reserve(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::string& v = values[i];
    double x = 0;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
    if (ec != std::errc() || end != v.data() + v.size() || !std::isfinite(x)) {
      throw ProtocolError(fmt::format("reply to {}: value {} ('{}') is not a number", echo, i + 1, v));
    }
    out.push_back(x);
  }
  return out;
}

Reply parse_reply(std::string_view text) {
  std::string_view s = trim(text);
  if (s.empty()) fail(text, "empty");
  if (s.back() == ';') s = trim(s.substr(0, s.size() - 1));

  const auto comma = s.find(',');
  if (comma == std::string_view::npos) fail(text, "expected 'ErrorID,{values},Command(...);'");
  Reply reply;
  const std::string_view id_text = trim(s.substr(0, comma));
  const auto [id_end, id_ec] = std::from_chars(id_text.data(), id_text.data() + id_text.size(), reply.error_id);
  if (id_text.empty() || id_ec != std::errc() || id_end != id_text.data() + id_text.size()) {
    fail(text, "the error id is not an integer");
  }

  std::string_view rest = trim(s.substr(comma + 1));
  if (rest.empty() || rest.front() != '{') fail(text, "expected '{' after the error id");
  int depth = 0;
  std::size_t close = std::string_view::npos;
  std::size_t item_start = 1;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    const char c = rest[i];
    if (c == '{' || c == '[' || c == '(') ++depth;
    if (c == '}' || c == ']' || c == ')') {
      --depth;
      if (depth < 0) fail(text, "unbalanced brackets in the values");
      if (depth == 0) {
        if (c != '}') fail(text, "the values must be closed by '}'");
        close = i;
        break;
      }
    }
    if (c == ',' && depth == 1) {
      reply.values.emplace_back(trim(rest.substr(item_start, i - item_start)));
      item_start = i + 1;
    }
  }
  if (close == std::string_view::npos) fail(text, "the values are not closed by '}'");
  const std::string_view last = trim(rest.substr(item_start, close - item_start));
  if (!last.empty() || !reply.values.empty()) reply.values.emplace_back(last);
  for (const std::string& v : reply.values) {
    if (v.empty()) fail(text, "empty item in the values");
  }

  rest = trim(rest.substr(close + 1));
  if (rest.empty() || rest.front() != ',') fail(text, "expected ',' and the command after the values");
  const std::string_view echo = trim(rest.substr(1));
  std::size_t name_end = 0;
  while (name_end < echo.size() && is_name_char(echo[name_end])) ++name_end;
  if (name_end == 0 || name_end >= echo.size() || echo[name_end] != '(' || echo.back() != ')') {
    fail(text, "the echoed command is not of the form Name(...)");
  }
  if (echo.find(';') != std::string_view::npos) fail(text, "more than one reply in one message");
  reply.echo = std::string(echo);
  return reply;
}

std::string error_message(int error_id) {
  if (error_id == 0) return "no error";
  if (error_id == -1) {
    // The usual cause on a new set-up (Dobot-Arm/TCP-IP-4Axis-Python #4, README FAQ).
    return "the command failed to execute (-1): usually the controller is not in TCP/IP mode (DobotStudio Pro: "
           "select 'TCP/IP secondary development'); otherwise the arm is not enabled, in alarm, or the target is "
           "unreachable";
  }
  if (error_id == -10000) return "unknown command (-10000)";
  if (error_id == -20000) return "wrong number of parameters (-20000)";
  if (error_id < -30000 && error_id > -40000) {
    return fmt::format("parameter {} has the wrong type ({})", -30000 - error_id, error_id);
  }
  if (error_id < -40000 && error_id > -50000) {
    return fmt::format("parameter {} is out of range ({})", -40000 - error_id, error_id);
  }
  return fmt::format("controller error {}", error_id);
}

std::string command_name(std::string_view command) {
  command = trim(command);
  std::size_t end = 0;
  while (end < command.size() && is_name_char(command[end])) ++end;
  return std::string(command.substr(0, end));
}

std::string wire_number(double value) {
  std::string s = fmt::format("{:.4f}", value);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

namespace {
std::string format_move(std::string_view name, std::string_view speed_key, double x_mm, double y_mm, double z_mm,
                        double r_deg, std::optional<int> speed) {
  std::string s =
      fmt::format("{}({},{},{},{}", name, wire_number(x_mm), wire_number(y_mm), wire_number(z_mm), wire_number(r_deg));
  if (speed) s += fmt::format(",{}={}", speed_key, *speed);
  return s + ")";
}
}  // namespace

std::string format_movl(double x_mm, double y_mm, double z_mm, double r_deg, std::optional<int> speed_ratio_percent) {
  return format_move("MovL", "SpeedL", x_mm, y_mm, z_mm, r_deg, speed_ratio_percent);
}

std::string format_movj(double x_mm, double y_mm, double z_mm, double r_deg, std::optional<int> speed_ratio_percent) {
  return format_move("MovJ", "SpeedJ", x_mm, y_mm, z_mm, r_deg, speed_ratio_percent);
}

std::string format_speed_factor(int ratio_percent) { return fmt::format("SpeedFactor({})", ratio_percent); }

std::string robot_mode_name(long long mode) {
  static constexpr const char* kNames[] = {"ROBOT_MODE_INIT",     "ROBOT_MODE_BRAKE_OPEN", "ROBOT_MODE_POWER_STATUS",
                                           "ROBOT_MODE_DISABLED", "ROBOT_MODE_ENABLE",     "ROBOT_MODE_BACKDRIVE",
                                           "ROBOT_MODE_RUNNING",  "ROBOT_MODE_RECORDING",  "ROBOT_MODE_ERROR",
                                           "ROBOT_MODE_PAUSE",    "ROBOT_MODE_JOG"};
  if (mode >= 1 && mode <= 11) return fmt::format("{} ({})", kNames[mode - 1], mode);
  return fmt::format("unknown mode ({})", mode);
}

}  // namespace c2f::robot::mg400
