#pragma once
// A fake Dobot MG400 controller on 127.0.0.1 (ephemeral ports) for the tests: it speaks the
// TCP/IP protocol on the dashboard, motion and feedback ports, moves its tool pose toward
// queued MovL / MovJ targets at the commanded speed (straight line, constant speed), streams
// 1440-byte feedback packets every 8 ms, logs every command it receives, and injects faults.
// All threads are joined by the destructor; every socket call is bounded by a short timeout.
#include <array>
#include <atomic>
#include <chrono>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "robot/mg400/tcp_socket.hpp"

namespace c2f::robot::mg400::testing {

enum class Port { kDashboard, kMotion, kFeedback };

struct LoggedCommand {
  Port port;
  std::string text;
  std::chrono::steady_clock::time_point received;
};

struct FakeMg400Options {
  /// x, y, z (mm), r (deg) at start.
  std::array<double, 4> start_pose{300, 0, 150, 0};
  /// Tool speed at SpeedL=100 and SpeedFactor 100, mm/s.
  double full_scale_speed_mm_s = 1000;
  std::chrono::milliseconds feedback_period{8};
  /// Mode before EnableRobot (4: disabled).
  long long initial_mode = 4;
};

class FakeMg400 {
 public:
  explicit FakeMg400(FakeMg400Options options = {});
  ~FakeMg400();
  FakeMg400(const FakeMg400&) = delete;
  FakeMg400& operator=(const FakeMg400&) = delete;

  int dashboard_port() const { return dashboard_.port(); }
  int motion_port() const { return motion_.port(); }
  int feedback_port() const { return feedback_.port(); }

  std::vector<LoggedCommand> log() const;
  /// The logged command texts on one port, in order.
  std::vector<std::string> commands(Port port) const;
  /// Waits up to `timeout` for a command named `name` received at or after `since`.
  bool wait_for_command(const std::string& name, std::chrono::steady_clock::time_point since,
                        std::chrono::milliseconds timeout) const;
  std::array<double, 4> pose() const;
  long long mode() const;

  // Fault injection.
  /// Closes the current connection on `port` (a new one is accepted afterwards).
  void drop_connection(Port port);
  /// The next command named `name` is answered with `error_id`.
  void fail_next(const std::string& name, int error_id);
  /// The next command named `name` gets `reply` verbatim instead of its reply.
  void malform_next(const std::string& name, std::string reply);
  /// The next command named `name` gets no reply at all.
  void ignore_next(const std::string& name);
  /// Enters alarm: mode 9, ErrorStatus set, motion stopped (as a collision would).
  void raise_alarm();
  /// The servo stops following the queue (the pose freezes, the queue stays): a stuck axis.
  void freeze_motion();
  /// Stops streaming feedback (the connection stays open).
  void stall_feedback();
  /// Sends the first `bytes` of a packet, then closes the feedback connection.
  void send_short_packet(std::size_t bytes);
  /// The next packet carries a wrong test value.
  void send_wrong_test_value();

 private:
  struct Target {
    std::array<double, 4> pose;
    double speed_mm_s;
  };
  struct Injection {
    enum Kind { kError, kMalformed, kIgnore } kind;
    std::string name;
    int error_id = 0;
    std::string reply;
  };

  void serve_commands(Port port);
  void serve_feedback();
  /// The reply to `command` (empty: send none). Called without the state lock.
  std::string handle(Port port, const std::string& command);
  void advance_motion_locked(double dt_s);

  FakeMg400Options options_;
  TcpListener dashboard_, motion_, feedback_;
  std::atomic<bool> stop_{false};
  std::array<std::atomic<bool>, 3> drop_{};

  mutable std::mutex mutex_;
  std::vector<LoggedCommand> log_;
  std::array<double, 4> pose_;
  std::deque<Target> queue_;
  long long mode_;
  bool error_ = false;
  bool enabled_ = false;
  int speed_factor_ = 100;
  std::vector<Injection> injections_;
  bool stall_ = false;
  bool frozen_ = false;
  std::optional<std::size_t> short_packet_;
  bool wrong_test_value_ = false;

  std::vector<std::thread> threads_;
};

}  // namespace c2f::robot::mg400::testing
