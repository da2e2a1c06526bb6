#include "fake_mg400.hpp"

#include <fmt/format.h>

#include <strings.h>
#include <algorithm>
#include <charconv>
#include <cmath>

#include "robot/mg400/feedback_packet.hpp"
#include "robot/mg400/protocol.hpp"

namespace c2f::robot::mg400::testing {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kPoll = std::chrono::milliseconds(5);

bool same_name(const std::string& a, const std::string& b) { return ::strcasecmp(a.c_str(), b.c_str()) == 0; }

/// The arguments between the parentheses, split at commas.
std::vector<std::string> arguments(const std::string& command) {
  std::vector<std::string> out;
  const auto open = command.find('(');
  const auto close = command.rfind(')');
  if (open == std::string::npos || close == std::string::npos || close < open) return out;
  const std::string inside = command.substr(open + 1, close - open - 1);
  if (inside.empty()) return out;
  std::size_t start = 0;
  for (;;) {
    const auto comma = inside.find(',', start);
    out.push_back(inside.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::optional<double> number(const std::string& s) {
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::string reply(int error_id, const std::string& values, const std::string& command) {
  return fmt::format("{},{{{}}},{};", error_id, values, command);
}

}  // namespace

FakeMg400::FakeMg400(FakeMg400Options options)
    : options_(options),
      pose_(options.start_pose),
      mode_(options.initial_mode),
      speed_factor_(options.initial_speed_factor) {
  if (!options_.initial_alarm_ids.empty()) {
    mode_ = static_cast<long long>(RobotModeValue::kError);
    error_ = true;
    queue_stopped_ = true;
    alarm_ids_ = options_.initial_alarm_ids;
  }
  threads_.emplace_back([this] { serve_commands(Port::kDashboard); });
  threads_.emplace_back([this] { serve_commands(Port::kMotion); });
  threads_.emplace_back([this] { serve_feedback(); });
}

FakeMg400::~FakeMg400() {
  stop_ = true;
  for (std::thread& t : threads_) t.join();
}

std::vector<LoggedCommand> FakeMg400::log() const {
  std::lock_guard lock(mutex_);
  return log_;
}

std::vector<std::string> FakeMg400::commands(Port port) const {
  std::vector<std::string> out;
  for (const LoggedCommand& c : log()) {
    if (c.port == port) out.push_back(c.text);
  }
  return out;
}

bool FakeMg400::wait_for_command(const std::string& name, Clock::time_point since,
                                 std::chrono::milliseconds timeout) const {
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    for (const LoggedCommand& c : log()) {
      if (c.received >= since && same_name(command_name(c.text), name)) return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

std::array<double, 4> FakeMg400::pose() const {
  std::lock_guard lock(mutex_);
  return pose_;
}

long long FakeMg400::mode() const {
  std::lock_guard lock(mutex_);
  return mode_;
}

void FakeMg400::drop_connection(Port port) { drop_[static_cast<int>(port)] = true; }

void FakeMg400::fail_next(const std::string& name, int error_id) {
  std::lock_guard lock(mutex_);
  injections_.push_back({Injection::kError, name, error_id, {}});
}

void FakeMg400::malform_next(const std::string& name, std::string text) {
  std::lock_guard lock(mutex_);
  injections_.push_back({Injection::kMalformed, name, 0, std::move(text)});
}

void FakeMg400::ignore_next(const std::string& name) {
  std::lock_guard lock(mutex_);
  injections_.push_back({Injection::kIgnore, name, 0, {}});
}

void FakeMg400::raise_alarm(std::vector<int> controller_ids, std::vector<int> servo_j2_ids) {
  std::lock_guard lock(mutex_);
  mode_ = static_cast<long long>(RobotModeValue::kError);
  error_ = true;
  queue_.clear();
  queue_stopped_ = true;
  alarm_ids_ = std::move(controller_ids);
  servo_j2_ids_ = std::move(servo_j2_ids);
}

void FakeMg400::make_alarm_sticky() {
  std::lock_guard lock(mutex_);
  sticky_alarm_ = true;
}

void FakeMg400::ignore_continue() {
  std::lock_guard lock(mutex_);
  ignore_continue_ = true;
}

void FakeMg400::set_mode(long long mode) {
  std::lock_guard lock(mutex_);
  mode_ = mode;
  if (mode == static_cast<long long>(RobotModeValue::kPowerOff)) enabled_ = false;
}

void FakeMg400::freeze_motion() {
  std::lock_guard lock(mutex_);
  frozen_ = true;
}

void FakeMg400::stall_feedback() {
  std::lock_guard lock(mutex_);
  stall_ = true;
}

void FakeMg400::send_short_packet(std::size_t bytes) {
  std::lock_guard lock(mutex_);
  short_packet_ = bytes;
}

void FakeMg400::send_wrong_test_value() {
  std::lock_guard lock(mutex_);
  wrong_test_value_ = true;
}

void FakeMg400::serve_commands(Port port) {
  TcpListener& listener = port == Port::kDashboard ? dashboard_ : motion_;
  while (!stop_) {
    TcpConnection connection = listener.accept(kPoll);
    if (!connection.is_open()) continue;
    drop_[static_cast<int>(port)] = false;
    while (!stop_ && !drop_[static_cast<int>(port)]) {
      std::string command;
      try {
        command = connection.read_until(')', kPoll);
      } catch (const ConnectionError& e) {
        if (e.timed_out()) continue;
        break;  // the client went away: accept the next one
      }
      // Commands are "Name(args)"; strip anything before the name (separators, newlines).
      const auto first = command.find_first_not_of(" \r\n\t;");
      command = first == std::string::npos ? std::string() : command.substr(first);
      {
        std::lock_guard lock(mutex_);
        log_.push_back({port, command, Clock::now()});
      }
      const std::string answer = handle(port, command);
      if (answer.empty()) continue;
      try {
        connection.send_all(answer, std::chrono::milliseconds(100));
      } catch (const ConnectionError&) {
        break;
      }
    }
    connection.close();
  }
}

std::string FakeMg400::handle(Port port, const std::string& command) {
  const std::string name = command_name(command);
  {
    std::lock_guard lock(mutex_);
    const auto it = std::find_if(injections_.begin(), injections_.end(),
                                 [&](const Injection& i) { return same_name(i.name, name); });
    if (it != injections_.end()) {
      const Injection injection = *it;
      injections_.erase(it);
      switch (injection.kind) {
        case Injection::kError: return reply(injection.error_id, "", command);
        case Injection::kMalformed: return injection.reply;
        case Injection::kIgnore: return {};
      }
    }
  }
  const std::vector<std::string> args = arguments(command);

  if (port == Port::kMotion) {
    if (same_name(name, "Sync")) {
      while (!stop_) {
        {
          std::lock_guard lock(mutex_);
          if (queue_.empty()) break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
      return reply(0, "", command);
    }
    if (!same_name(name, "MovL") && !same_name(name, "MovJ")) return reply(-10000, "", command);
    if (args.size() < 4 || args.size() > 5) return reply(-20000, "", command);
    std::array<double, 4> target{};
    for (int i = 0; i < 4; ++i) {
      const auto v = number(args[i]);
      if (!v) return reply(-30001 - i, "", command);
      target[i] = *v;
    }
    double ratio = 100;
    if (args.size() == 5) {
      const std::string key = same_name(name, "MovL") ? "SpeedL=" : "SpeedJ=";
      const auto v = args[4].rfind(key, 0) == 0 ? number(args[4].substr(key.size())) : std::nullopt;
      if (!v || *v < 1 || *v > 100) return reply(-40005, "", command);
      ratio = *v;
    }
    std::lock_guard lock(mutex_);
    if (!enabled_ || mode_ == static_cast<long long>(RobotModeValue::kError)) return reply(-1, "", command);
    // Queued even while the queue is stopped: it runs after Continue (or never).
    queue_.push_back({target, options_.full_scale_speed_mm_s * ratio / 100.0, {}});
    return reply(0, "", command);
  }

  std::lock_guard lock(mutex_);
  if (same_name(name, "EnableRobot")) {
    if (mode_ == static_cast<long long>(RobotModeValue::kError) ||
        mode_ == static_cast<long long>(RobotModeValue::kPowerOff)) {
      return reply(-1, "", command);
    }
    enabled_ = true;
    mode_ = static_cast<long long>(RobotModeValue::kEnabled);
    return reply(0, "", command);
  }
  if (same_name(name, "DisableRobot")) {
    enabled_ = false;
    queue_.clear();
    if (mode_ != static_cast<long long>(RobotModeValue::kError))
      mode_ = static_cast<long long>(RobotModeValue::kDisabled);
    return reply(0, "", command);
  }
  if (same_name(name, "ClearError")) {
    if (sticky_alarm_) return reply(0, "", command);
    error_ = false;
    alarm_ids_.clear();
    servo_j2_ids_.clear();
    if (mode_ == static_cast<long long>(RobotModeValue::kError)) {
      mode_ = static_cast<long long>(enabled_ ? RobotModeValue::kEnabled : RobotModeValue::kDisabled);
    }
    return reply(0, "", command);  // the queue stays stopped until Continue
  }
  if (same_name(name, "Continue")) {
    if (!error_ && !ignore_continue_) {
      queue_stopped_ = false;
      if (mode_ == static_cast<long long>(RobotModeValue::kPause)) {
        mode_ = static_cast<long long>(RobotModeValue::kEnabled);
      }
    }
    return reply(0, "", command);
  }
  if (same_name(name, "User") || same_name(name, "Tool") || same_name(name, "AccL")) {
    const auto v = args.size() == 1 ? number(args[0]) : std::nullopt;
    if (args.size() != 1) return reply(-20000, "", command);
    if (!v) return reply(-30001, "", command);
    // Frames 0 and 1 are "calibrated"; the guide answers -1 for an index that does not exist.
    if (!same_name(name, "AccL") && (*v < 0 || *v > 1)) return reply(-1, "", command);
    if (same_name(name, "AccL") && (*v < 1 || *v > 100)) return reply(-40001, "", command);
    queue_.push_back({pose_, 0, command});
    return reply(0, "", command);
  }
  if (same_name(name, "GetErrorID")) {
    const auto list = [](const std::vector<int>& ids) {
      std::string out;
      for (int id : ids) {
        if (!out.empty()) out += ',';
        out += std::to_string(id);
      }
      return "[" + out + "]";
    };
    return reply(0, fmt::format("[{},[],{},[],[]]", list(alarm_ids_), list(servo_j2_ids_)), command);
  }
  if (same_name(name, "ResetRobot")) {
    queue_.clear();
    if (mode_ == static_cast<long long>(RobotModeValue::kRunning))
      mode_ = static_cast<long long>(RobotModeValue::kEnabled);
    return reply(0, "", command);
  }
  if (same_name(name, "SpeedFactor")) {
    const auto v = args.size() == 1 ? number(args[0]) : std::nullopt;
    if (args.size() != 1) return reply(-20000, "", command);
    if (!v) return reply(-30001, "", command);
    if (*v < 1 || *v > 100) return reply(-40001, "", command);
    speed_factor_ = static_cast<int>(*v);
    return reply(0, "", command);
  }
  if (same_name(name, "RobotMode")) return reply(0, std::to_string(mode_), command);
  if (same_name(name, "GetPose")) {
    const double dx = user_ != 0 ? options_.user_frame_offset_mm : 0.0;
    return reply(0,
                 fmt::format("{},{},{},{}", wire_number(pose_[0] - dx), wire_number(pose_[1]), wire_number(pose_[2]),
                             wire_number(pose_[3])),
                 command);
  }
  return reply(-10000, "", command);
}

void FakeMg400::advance_motion_locked(double dt_s) {
  using M = RobotModeValue;
  const auto is = [this](M m) { return mode_ == static_cast<long long>(m); };
  if (frozen_ || queue_stopped_ || !enabled_ || is(M::kError) || is(M::kPause) || is(M::kBackdrive) || is(M::kJog) ||
      is(M::kPowerOff)) {
    return;
  }
  while (!queue_.empty() && dt_s > 0) {
    const Target& t = queue_.front();
    if (!t.setting.empty()) {
      const auto v = number(arguments(t.setting).at(0));
      if (same_name(command_name(t.setting), "User")) user_ = static_cast<int>(*v);
      if (same_name(command_name(t.setting), "Tool")) tool_ = static_cast<int>(*v);
      queue_.pop_front();
      continue;
    }
    mode_ = static_cast<long long>(RobotModeValue::kRunning);
    const double dx = t.pose[0] - pose_[0], dy = t.pose[1] - pose_[1], dz = t.pose[2] - pose_[2];
    const double dr = t.pose[3] - pose_[3];
    const double distance = std::sqrt(dx * dx + dy * dy + dz * dz);
    // r turns at the same fraction as the position (1 deg counts as 1 mm for a pure rotation).
    const double length = std::max(distance, std::abs(dr));
    const double speed_mm_s = t.speed_mm_s * speed_factor_ / 100.0;
    const double step = speed_mm_s * dt_s;
    if (length <= step) {
      pose_ = t.pose;
      dt_s -= length / speed_mm_s;
      queue_.pop_front();
      continue;
    }
    const double f = step / length;
    pose_[0] += f * dx;
    pose_[1] += f * dy;
    pose_[2] += f * dz;
    pose_[3] += f * dr;
    dt_s = 0;
  }
  if (queue_.empty() && mode_ == static_cast<long long>(RobotModeValue::kRunning)) {
    mode_ = static_cast<long long>(RobotModeValue::kEnabled);
  }
}

void FakeMg400::serve_feedback() {
  while (!stop_) {
    TcpConnection connection = feedback_.accept(kPoll);
    if (!connection.is_open()) continue;
    drop_[static_cast<int>(Port::kFeedback)] = false;
    auto last = Clock::now();
    auto next = last;
    while (!stop_ && !drop_[static_cast<int>(Port::kFeedback)]) {
      std::this_thread::sleep_until(next);
      next += options_.feedback_period;
      std::vector<std::uint8_t> bytes;
      bool close_after = false;
      {
        std::lock_guard lock(mutex_);
        const auto now = Clock::now();
        advance_motion_locked(std::chrono::duration<double>(now - last).count());
        last = now;
        if (stall_) continue;
        FeedbackPacket p;
        p.robot_mode = static_cast<std::uint64_t>(mode_);
        p.timestamp_ms = static_cast<std::uint64_t>(
            std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count());
        p.speed_scaling = speed_factor_ / 100.0;
        p.tool_actual = pose_;
        p.tool_target = queue_.empty() ? pose_ : queue_.back().pose;
        p.queue_running = enabled_ && !queue_stopped_ && !error_;
        p.queue_paused = mode_ == static_cast<long long>(RobotModeValue::kPause);
        p.user = static_cast<std::uint8_t>(user_);
        p.tool = static_cast<std::uint8_t>(tool_);
        p.robot_type = 1;
        p.enabled = enabled_;
        p.running = !queue_.empty();
        p.error = error_;
        if (wrong_test_value_) {
          p.test_value = 0xDEADBEEFDEADBEEFULL;
          wrong_test_value_ = false;
        }
        bytes = encode_feedback(p);
        if (short_packet_) {
          bytes.resize(std::min(*short_packet_, bytes.size()));
          short_packet_.reset();
          close_after = true;
        }
      }
      try {
        connection.send_all(bytes, std::chrono::milliseconds(100));
      } catch (const ConnectionError&) {
        break;
      }
      if (close_after) break;
    }
    connection.close();
  }
}

}  // namespace c2f::robot::mg400::testing
