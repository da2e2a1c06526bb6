// `c2f robot check --ip IP`: connects to an MG400's three TCP/IP ports, reads its mode, pose,
// alarm ids (GetErrorID) and a second of feedback packets (SpeedFactor, queue flags, frames,
// robot type), moves nothing, enables nothing. The controller reports no firmware version over
// TCP/IP; the check infers the floor c2f needs (1.5.6.0: GetErrorID answers) and says so.
// Exit 0 when the arm is reachable, not in alarm and GetErrorID answers; 1 otherwise; 2 for
// bad options.
#include <fmt/format.h>

#include <array>
#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "app/registry.hpp"
#include "robot/mg400/mg400_client.hpp"
#include "robot/mg400/speed.hpp"

namespace c2f::app {
namespace {

using namespace std::chrono_literals;
namespace mg = robot::mg400;

struct CheckOptions {
  mg::Mg400Endpoint endpoint;
  int timeout_ms = 2000;
  double listen_s = 1.0;
  bool json = false;
};

/// What `c2f robot check` found, for the text report.
struct CheckFindings {
  long long mode;
  std::array<double, 4> pose;
  mg::AlarmReport alarms;
  std::string firmware;
  double rate_hz;
  mg::FeedbackPacket p;
  int speed_factor;
  int expected_period_ms;
  bool alarm;
};

void print_check(const CheckOptions& o, const CheckFindings& f) {
  const mg::FeedbackPacket& p = f.p;
  const auto& pose = f.pose;
  const long long mode = f.mode;
  const double rate_hz = f.rate_hz;
  const int speed_factor = f.speed_factor, expected_period_ms = f.expected_period_ms;
  const bool alarm = f.alarm;
  const auto& alarms = f.alarms;
  const std::string& firmware = f.firmware;
  fmt::print("MG400 at {} (dashboard {}, motion {}, feedback {})\n", o.endpoint.host, o.endpoint.dashboard_port,
             o.endpoint.motion_port, o.endpoint.feedback_port);
  fmt::print("  mode      {}\n", mg::robot_mode_name(mode));
  fmt::print("  pose      x {:.2f} y {:.2f} z {:.2f} mm, r {:.2f} deg (GetPose)\n", pose[0], pose[1], pose[2], pose[3]);
  fmt::print("  feedback  {:.0f} packets/s, test value ok, mode {}, enabled {}, running {}, error {}\n", rate_hz,
             p.robot_mode, p.enabled ? "yes" : "no", p.running ? "yes" : "no", p.error ? "YES" : "no");
  fmt::print("            tool x {:.2f} y {:.2f} z {:.2f} mm, r {:.2f} deg\n", p.tool_actual[0], p.tool_actual[1],
             p.tool_actual[2], p.tool_actual[3]);
  fmt::print("            SpeedFactor {} (SpeedScaling {}), queue {}{}, User {} Tool {}, RobotType {}{}\n",
             speed_factor > 0 ? fmt::format("{} %", speed_factor) : std::string("unknown"), p.speed_scaling,
             p.queue_running ? "running" : "STOPPED", p.queue_paused ? " (paused)" : "", p.user, p.tool, p.robot_type,
             p.robot_type == 1 ? " (MG400)" : "");
  fmt::print("            expected every {} ms on port {}\n", expected_period_ms, o.endpoint.feedback_port);
  fmt::print("  alarms    {}\n", mg::describe(alarms));
  fmt::print("  firmware  {}\n", firmware);
  if (alarm) fmt::print("  ALARM: clear its cause, then ClearError + Continue (`c2f run ... --clear-error`)\n");
  if (!p.queue_running && !alarm) {
    fmt::print("  the motion queue is stopped: `c2f run ... --clear-error` sends Continue\n");
  }
}

int run_check(const CheckOptions& o) {
  nlohmann::ordered_json out;
  out["host"] = o.endpoint.host;
  out["ports"] = {o.endpoint.dashboard_port, o.endpoint.motion_port, o.endpoint.feedback_port};
  const auto report_failure = [&](const std::string& why) {
    if (o.json) {
      out["ok"] = false;
      out["error"] = why;
      fmt::print("{}\n", out.dump());
    } else {
      fmt::print(stderr, "MG400 check failed: {}\n", why);
    }
    return kExitTaskFailed;
  };
  try {
    mg::ClientTimeouts timeouts;
    timeouts.connect = std::chrono::milliseconds(o.timeout_ms);
    timeouts.reply = std::chrono::milliseconds(o.timeout_ms);
    mg::Mg400Client client(o.endpoint, timeouts);
    const long long mode = client.robot_mode();
    const auto pose = client.get_pose();
    // Firmware below 1.5.6.0 does not answer GetErrorID (HarvestX/MG400_ROS2 #22); Dobot's demo
    // needs 1.5.6.0 and its FAQ recommends 1.6.0.0, the version of the guide c2f follows.
    const mg::AlarmReport alarms = client.get_error_ids();
    const bool error_id_ok = alarms.problem.empty();
    const std::string firmware = error_id_ok
                                     ? "GetErrorID answers: 1.5.6.0 or later (c2f is checked against 1.6.0.0)"
                                     : "GetErrorID not understood: firmware probably below 1.5.6.0; update to 1.6.0.0";

    // Listen to the feedback stream: packet rate and the newest packet.
    const auto start = std::chrono::steady_clock::now();
    std::uint64_t first_sequence = 0;
    std::optional<mg::FeedbackSample> newest;
    while (std::chrono::steady_clock::now() - start < std::chrono::duration<double>(o.listen_s)) {
      if (const std::string why = client.feedback_error(); !why.empty()) return report_failure(why);
      newest = client.latest_feedback();
      if (newest && first_sequence == 0) first_sequence = newest->sequence;
      std::this_thread::sleep_for(5ms);
    }
    if (!newest) return report_failure(fmt::format("no feedback packet within {:.1f} s", o.listen_s));
    const double rate_hz = static_cast<double>(newest->sequence - first_sequence) / o.listen_s;
    const mg::FeedbackPacket& p = newest->packet;
    const bool alarm = mode == static_cast<long long>(mg::RobotModeValue::kError) || p.error;
    const int speed_factor = mg::speed_factor_from_scaling(p.speed_scaling);
    const int expected_period_ms = mg::feedback_period_ms_for_port(o.endpoint.feedback_port);
    const bool ok = !alarm && error_id_ok;

    if (o.json) {
      out["ok"] = ok;
      out["robot_mode"] = mode;
      out["robot_mode_name"] = mg::robot_mode_name(mode);
      out["pose_mm_deg"] = pose;
      out["alarms"] = mg::describe(alarms);
      out["alarm_ids"] = {{"controller", alarms.controller}, {"servo", alarms.servo}, {"other", alarms.unattributed}};
      out["firmware"] = firmware;
      out["feedback"] = {{"rate_hz", rate_hz},
                         {"robot_mode", p.robot_mode},
                         {"tool_actual_mm_deg", p.tool_actual},
                         {"enabled", p.enabled},
                         {"running", p.running},
                         {"error", p.error},
                         {"speed_scaling", p.speed_scaling},
                         {"speed_factor_percent", speed_factor},
                         {"queue_running", p.queue_running},
                         {"queue_paused", p.queue_paused},
                         {"user", p.user},
                         {"tool", p.tool},
                         {"robot_type", p.robot_type},
                         {"expected_period_ms", expected_period_ms}};
      fmt::print("{}\n", out.dump());
    } else {
      print_check(o, {mode, pose, alarms, firmware, rate_hz, p, speed_factor, expected_period_ms, alarm});
    }
    return ok ? kExitSuccess : kExitTaskFailed;
  } catch (const std::exception& e) {
    return report_failure(e.what());
  }
}

}  // namespace

void add_robot_command(CLI::App& app, CommandContext& context) {
  CLI::App* robot = app.add_subcommand("robot", "Talk to the real robot (Dobot MG400)");
  robot->require_subcommand(1);
  auto o = std::make_shared<CheckOptions>();
  CLI::App* check = robot->add_subcommand("check", "Connect, read the mode, pose and feedback; move nothing");
  check->add_option("--ip", o->endpoint.host, "Controller address (LAN1 default 192.168.1.6)")->required();
  check->add_option("--dashboard-port", o->endpoint.dashboard_port, "Dashboard port")
      ->capture_default_str()
      ->check(CLI::Range(1, 65535));
  check->add_option("--motion-port", o->endpoint.motion_port, "Motion port")
      ->capture_default_str()
      ->check(CLI::Range(1, 65535));
  check->add_option("--feedback-port", o->endpoint.feedback_port, "Feedback port (30004: 8 ms, 30005: 200 ms packets)")
      ->capture_default_str()
      ->check(CLI::Range(1, 65535));
  check->add_option("--timeout-ms", o->timeout_ms, "Connect / reply timeout")
      ->capture_default_str()
      ->check(CLI::Range(10, 60000));
  check->add_option("--listen-s", o->listen_s, "How long to listen to the feedback stream")
      ->capture_default_str()
      ->check(CLI::Range(0.05, 60.0));
  check->add_flag("--json", o->json, "Machine-readable output");
  check->callback([o, &context] { context.exit_code = run_check(*o); });
}

}  // namespace c2f::app
