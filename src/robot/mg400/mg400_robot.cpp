#include "robot/mg400/mg400_robot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "geometry/angles.hpp"
#include "geometry/units.hpp"
#include "robot/mg400/robot_state.hpp"
#include "robot/mg400/speed.hpp"
#include "robot/mg400/wrist.hpp"

namespace c2f::robot::mg400 {
namespace {

using Clock = std::chrono::steady_clock;
using geometry::deg_to_rad;
using geometry::m_to_mm;
using geometry::mm_to_m;
using geometry::rad_to_deg;

std::string describe(const geometry::Pose4& p) {
  return fmt::format("({:.1f}, {:.1f}, {:.1f}) mm, r {:.1f} deg", m_to_mm(p.x_m), m_to_mm(p.y_m), m_to_mm(p.z_m),
                     rad_to_deg(p.r_rad));
}

std::string describe_wire(const std::array<double, 4>& w) {
  return fmt::format("({:.2f}, {:.2f}, {:.2f}) mm, r {:.2f} deg", w[0], w[1], w[2], w[3]);
}

bool in_alarm(const FeedbackPacket& p) {
  return p.robot_mode == static_cast<std::uint64_t>(RobotModeValue::kError) || p.error;
}

}  // namespace

Mg400Robot::Mg400Robot(Mg400Config config, std::unique_ptr<camera::EyeInHandCamera> camera,
                       std::unique_ptr<camera::TactipSensor> tactile)
    : config_(std::move(config)), camera_(std::move(camera)), tactile_(std::move(tactile)), start_(Clock::now()) {
  if (const std::string why = config_.limits.validate(); !why.empty()) {
    throw std::invalid_argument("MG400 safety limits: " + why);
  }
  const auto check_range = [](const char* what, int v, int lo, int hi) {
    if (v < lo || v > hi) throw std::invalid_argument(fmt::format("MG400 {} {} must be in {}..{}", what, v, lo, hi));
  };
  if (config_.speed_factor_percent) check_range("speed factor", *config_.speed_factor_percent, 1, 100);
  check_range("AccL", config_.accel_linear_percent, 1, 100);
  check_range("user frame", config_.user_frame, 0, 9);
  check_range("tool frame", config_.tool_frame, 0, 9);
  if (!(config_.full_scale_linear_speed_m_s > 0)) {
    throw std::invalid_argument("MG400 full-scale linear speed must be > 0");
  }
  if (!(config_.wrist_min_deg < config_.wrist_max_deg)) {
    throw std::invalid_argument("MG400 wrist range: min must be < max");
  }
  const int period_ms = config_.feedback_period.count() > 0
                            ? static_cast<int>(config_.feedback_period.count())
                            : feedback_period_ms_for_port(config_.endpoint.feedback_port);
  config_.feedback_period = std::chrono::milliseconds(period_ms);
  silence_limit_ = std::chrono::milliseconds(feedback_silence_limit_ms(period_ms));
  client_ = std::make_unique<Mg400Client>(config_.endpoint, config_.timeouts);
  start_up();
  watchdog_ = std::thread([this] { watchdog_loop(); });
}

void Mg400Robot::start_up() {
  const std::string where = config_.endpoint.host;
  // The first feedback packet: the state checks and the silence watchdog start from it.
  const auto deadline = Clock::now() + config_.timeouts.connect + config_.feedback_period;
  while (!client_->latest_feedback()) {
    if (const std::string why = client_->feedback_error(); !why.empty()) throw ConnectionError(why, false);
    if (Clock::now() > deadline) {
      throw ConnectionError(fmt::format("MG400 at {}:{}: no feedback packet within {} ms", where,
                                        config_.endpoint.feedback_port, config_.timeouts.connect.count()),
                            true);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }

  if (config_.clear_error_on_start) recover();
  const long long mode = client_->robot_mode();
  if (mode == static_cast<long long>(RobotModeValue::kError)) {
    throw std::runtime_error(fmt::format(
        "MG400 at {} is in alarm ({}): {}. Clear the cause, then start with --clear-error (ClearError + Continue)",
        where, robot_mode_name(mode), alarm_ids_text()));
  }
  if (mode == static_cast<long long>(RobotModeValue::kRunning)) {
    throw std::runtime_error(
        fmt::format("MG400 at {}: the arm is already moving (mode 7): another program or DobotStudio is running it",
                    where));
  }
  if (mode != static_cast<long long>(RobotModeValue::kDisabled)) {
    if (const std::string why = state_refusal(mode, true); !why.empty()) {
      throw std::runtime_error(fmt::format("MG400 at {}: {}; nothing was sent", where, why));
    }
  }
  client_->enable_robot();

  if (config_.speed_factor_percent) {
    client_->speed_factor(*config_.speed_factor_percent);
    speed_factor_ = *config_.speed_factor_percent;
  } else {
    const double scaling = newest_packet().speed_scaling;
    speed_factor_ = speed_factor_from_scaling(scaling);
    if (speed_factor_ == 0) {
      throw std::runtime_error(fmt::format(
          "MG400 at {}: cannot read the global SpeedFactor (feedback SpeedScaling = {}): pass --speed-factor N", where,
          scaling));
    }
  }

  // User, Tool and AccL are queue commands: Sync() returns once the queue has run them, which
  // also proves that the queue runs.
  const auto select = [&](const char* what, int index, void (Mg400Client::*command)(int)) {
    try {
      (client_.get()->*command)(index);
    } catch (const CommandError& e) {
      if (e.error_id() != -1) throw;
      throw std::runtime_error(
          fmt::format("MG400 at {}: {}({}) refused (-1): {} frame {} is not calibrated in "
                      "DobotStudio (or the controller is not in TCP/IP mode)",
                      where, what, index, what, index));
    }
  };
  select("User", config_.user_frame, &Mg400Client::select_user);
  select("Tool", config_.tool_frame, &Mg400Client::select_tool);
  client_->accel_linear(config_.accel_linear_percent);
  try {
    client_->sync(config_.recovery_timeout);
  } catch (const ConnectionError& e) {
    const FeedbackPacket p = newest_packet();
    throw std::runtime_error(fmt::format(
        "MG400 at {}: Sync() after User({}), Tool({}), AccL({}) did not return ({}): the motion queue is not running "
        "(feedback RunQueuedCmd {}, PauseCmdFlag {}). It stays stopped after an alarm until Continue: start with "
        "--clear-error (ClearError + Continue)",
        where, config_.user_frame, config_.tool_frame, config_.accel_linear_percent, e.what(), int{p.queue_running},
        int{p.queue_paused}));
  }

  // GetPose() answers in the selected frames; the feedback's ToolVectorActual must agree, or
  // c2f cannot know which frame its moves and poses are in.
  const std::array<double, 4> pose = client_->get_pose();
  const auto fresh = wait_for_feedback([](const FeedbackPacket&) { return true; }, config_.recovery_timeout);
  const std::array<double, 4> fed = (fresh ? *fresh : newest_packet()).tool_actual;
  const double gap_m = mm_to_m(std::hypot(pose[0] - fed[0], pose[1] - fed[1], pose[2] - fed[2]));
  const double gap_deg = std::abs(std::remainder(pose[3] - fed[3], 360.0));
  if (gap_m > config_.pose_agreement_tolerance_m || gap_deg > rad_to_deg(config_.arrival_tolerance_rad) * 2) {
    throw std::runtime_error(fmt::format(
        "MG400 at {}: GetPose() {} and the feedback's ToolVectorActual {} differ by {:.1f} mm, {:.1f} deg with "
        "User({}) Tool({}) selected: the two report different frames; select the frames DobotStudio calibrated "
        "(--user N --tool N) or use 0 0",
        where, describe_wire(pose), describe_wire(fed), m_to_mm(gap_m), gap_deg, config_.user_frame,
        config_.tool_frame));
  }
  last_pose_ = from_wire(pose);
}

Mg400Robot::~Mg400Robot() { shutdown(); }

void Mg400Robot::shutdown() {
  if (shut_down_) return;
  shut_down_ = true;
  stop_watchdog_ = true;
  if (watchdog_.joinable()) watchdog_.join();
  if (client_) {
    bool faulted = false;
    {
      std::lock_guard lock(state_mutex_);
      faulted = !fault_.empty() && !recovered_;
    }
    if (!faulted) {
      try {
        client_->disable_robot();
      } catch (const std::exception&) {
        // Closing anyway. ASSUMPTION (not in Dobot's guide): the controller disables an arm
        // whose TCP client went away. c2f does not rely on it: it disables the arm itself.
      }
    }
    client_->close();
  }
}

FeedbackPacket Mg400Robot::newest_packet() const {
  const auto sample = client_->latest_feedback();
  return sample ? sample->packet : FeedbackPacket{};
}

std::optional<FeedbackPacket> Mg400Robot::wait_for_feedback(const std::function<bool(const FeedbackPacket&)>& ok,
                                                            std::chrono::milliseconds timeout) const {
  const auto first = client_->latest_feedback();
  const std::uint64_t after = (first ? first->sequence : 0) + 1;  // a packet built after the command
  const auto deadline = Clock::now() + timeout;
  std::optional<FeedbackPacket> last;
  while (Clock::now() < deadline) {
    if (!client_->feedback_error().empty()) break;
    const auto sample = client_->latest_feedback();
    if (sample && sample->sequence > after) {
      last = sample->packet;
      if (ok(sample->packet)) return last;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return std::nullopt;
}

std::string Mg400Robot::alarm_ids_text() {
  try {
    return describe(client_->get_error_ids());
  } catch (const std::exception& e) {
    return fmt::format("GetErrorID() failed: {}", e.what());
  }
}

std::string Mg400Robot::recover() {
  const auto ms = config_.recovery_timeout.count();
  const FeedbackPacket before = newest_packet();
  std::string cleared;
  if (in_alarm(before) || client_->robot_mode() == static_cast<long long>(RobotModeValue::kError)) {
    cleared = alarm_ids_text();
  }
  client_->clear_error();
  if (!wait_for_feedback([](const FeedbackPacket& p) { return !in_alarm(p); }, config_.recovery_timeout)) {
    throw std::runtime_error(fmt::format(
        "recovery step 1 (ClearError) failed: the arm is still in alarm {} ms later ({}). Remove the alarm's cause; "
        "some alarms need the controller restarted",
        ms, alarm_ids_text()));
  }
  if (!newest_packet().enabled) {
    client_->enable_robot();
    if (!wait_for_feedback([](const FeedbackPacket& p) { return p.enabled; }, config_.recovery_timeout)) {
      throw std::runtime_error(
          fmt::format("recovery step 2 (EnableRobot) failed: EnableStatus still 0 after {} ms ({})", ms,
                      robot_mode_name(static_cast<long long>(newest_packet().robot_mode))));
    }
  }
  client_->continue_queue();
  if (!wait_for_feedback([](const FeedbackPacket& p) { return p.queue_running && !in_alarm(p); },
                         config_.recovery_timeout)) {
    const FeedbackPacket p = newest_packet();
    throw std::runtime_error(fmt::format(
        "recovery step 3 (Continue) failed: the motion queue is still stopped {} ms later (feedback RunQueuedCmd {}, "
        "PauseCmdFlag {}, {})",
        ms, int{p.queue_running}, int{p.queue_paused}, robot_mode_name(static_cast<long long>(p.robot_mode))));
  }
  {
    std::lock_guard lock(state_mutex_);
    recovered_ = true;
  }
  return cleared.empty() ? "recovered: ClearError, Continue; the queue runs"
                         : "recovered: ClearError, Continue; the queue runs (cleared: " + cleared + ")";
}

geometry::Pose4 Mg400Robot::from_wire(const std::array<double, 4>& v) const {
  return {mm_to_m(v[0]), mm_to_m(v[1]), mm_to_m(v[2]) - config_.table_z_in_base_m,
          geometry::wrap_angle(deg_to_rad(v[3]))};
}

std::array<double, 4> Mg400Robot::to_wire(const geometry::Pose4& p) const {
  return {m_to_mm(p.x_m), m_to_mm(p.y_m), m_to_mm(p.z_m + config_.table_z_in_base_m), rad_to_deg(p.r_rad)};
}

CommandResult Mg400Robot::move_linear(const geometry::Pose4& target, double speed_m_s) {
  return send_move(true, target, speed_m_s);
}

CommandResult Mg400Robot::move_joint(const geometry::Pose4& target, double speed_m_s) {
  return send_move(false, target, speed_m_s);
}

CommandResult Mg400Robot::send_move(bool linear, const geometry::Pose4& target, double speed_m_s) {
  if (std::string why = fault(); !why.empty()) return CommandResult::refused("MG400 fault: " + why);
  const FeedbackPacket state = newest_packet();
  if (std::string why = state_refusal(static_cast<long long>(state.robot_mode), state.enabled); !why.empty()) {
    return CommandResult::refused(why + "; no move was sent");
  }
  const geometry::Pose4 from = end_effector_pose();
  if (std::string why = config_.limits.check_speed(speed_m_s); !why.empty()) return CommandResult::refused(why);
  std::string why = linear ? config_.limits.check_segment(from, target) : config_.limits.check_pose(target);
  if (!why.empty()) return CommandResult::refused(why);
  const LinearSpeedPlan speed =
      plan_linear_speed(speed_m_s, config_.full_scale_linear_speed_m_s, speed_factor_, config_.max_speed_rounding);
  if (!speed.refusal.empty()) return CommandResult::refused(speed.refusal);

  std::array<double, 4> w = to_wire(target);
  const std::optional<double> r =
      choose_wire_r(state.tool_actual[3], w[3], config_.wrist_min_deg, config_.wrist_max_deg);
  if (!r) {
    return CommandResult::refused(
        fmt::format("r = {:.1f} deg cannot be reached inside the wrist range [{:.0f}, {:.0f}] deg (--wrist-range)",
                    w[3], config_.wrist_min_deg, config_.wrist_max_deg));
  }
  w[3] = *r;
  const int ratio = speed.speed_ratio_percent;
  const std::string command =
      linear ? format_movl(w[0], w[1], w[2], w[3], ratio) : format_movj(w[0], w[1], w[2], w[3], ratio);
  // The guide gives no rotation speed for MovL: a turn counts as 1 mm per degree (as the fake
  // controller runs it); the deadline's margin covers the difference.
  const double distance_m =
      std::max((target.position() - from.position()).norm(), mm_to_m(std::abs(w[3] - state.tool_actual[3])));
  const double nominal_s = distance_m / speed.effective_m_s;
  const auto sent = Clock::now();
  {
    // Marked before sending, so that a packet from before the command never counts as arrival.
    std::lock_guard lock(state_mutex_);
    motion_ =
        Motion{target, w, sent,
               sent + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.5 * nominal_s)) +
                   config_.move_timeout_margin};
  }
  try {
    client_->motion(command);
  } catch (const std::exception& e) {
    trigger_fault(e.what());
    return CommandResult::refused(fault());
  }
  return CommandResult::ok();
}

CommandResult Mg400Robot::move_velocity(const Twist4&) {
  return CommandResult::refused(
      "the MG400 backend has no continuous velocity mode (its TCP/IP interface has no Cartesian velocity command); "
      "use move_linear steps");
}

void Mg400Robot::stop() {
  {
    std::lock_guard lock(state_mutex_);
    motion_.reset();
  }
  state_changed_.notify_all();
  const std::string why = client_->send_stop(std::chrono::milliseconds(300));
  if (!why.empty()) trigger_fault("stop (ResetRobot) failed: " + why);
}

void Mg400Robot::update_motion_locked() const {
  if (!motion_) return;
  const std::optional<FeedbackSample> sample = client_->latest_feedback();
  if (!sample || sample->received <= motion_->sent || sample->sequence == motion_->last_sequence) return;
  motion_->last_sequence = sample->sequence;
  // Arrival is the pose converging: within tolerance in two consecutive packets. RunningStatus
  // (byte 1028) is not used: the guide's descriptions of it disagree (README, "Assumptions").
  const std::array<double, 4>& a = sample->packet.tool_actual;
  const std::array<double, 4>& t = motion_->target_wire;
  const bool at_target = mm_to_m(std::hypot(a[0] - t[0], a[1] - t[1], a[2] - t[2])) <= config_.arrival_tolerance_m &&
                         deg_to_rad(std::abs(std::remainder(a[3] - t[3], 360.0))) <= config_.arrival_tolerance_rad;
  motion_->converged_packets = at_target ? motion_->converged_packets + 1 : 0;
  if (motion_->converged_packets >= 2) {
    motion_.reset();
    state_changed_.notify_all();
  }
}

bool Mg400Robot::is_moving() const {
  std::lock_guard lock(state_mutex_);
  if (!fault_.empty()) return false;
  update_motion_locked();
  return motion_.has_value();
}

bool Mg400Robot::wait_until_arrived(std::chrono::milliseconds timeout) {
  std::unique_lock lock(state_mutex_);
  return state_changed_.wait_for(lock, timeout, [this] {
    update_motion_locked();
    return !motion_ || !fault_.empty();
  }) && fault_.empty();
}

geometry::Pose4 Mg400Robot::end_effector_pose() const {
  if (const auto sample = client_->latest_feedback()) return from_wire(sample->packet.tool_actual);
  std::lock_guard lock(state_mutex_);
  return last_pose_;
}

cv::Mat Mg400Robot::camera_image() {
  if (!camera_) throw camera::SensorError("the MG400 backend was started without an eye-in-hand camera (--camera)");
  return camera_->image();
}

CameraCalibration Mg400Robot::camera_calibration() const {
  if (!camera_) throw camera::SensorError("the MG400 backend was started without a camera calibration (--calibration)");
  return camera_->calibration();
}

cv::Mat Mg400Robot::tactile_image() {
  if (!tactile_) throw camera::SensorError("the MG400 backend was started without a TacTip camera (--tactile)");
  return tactile_->image();
}

TactileCalibration Mg400Robot::tactile_calibration() const {
  return tactile_ ? tactile_->calibration() : TactileCalibration{};
}

double Mg400Robot::now_s() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

std::string Mg400Robot::fault() const {
  std::lock_guard lock(state_mutex_);
  return fault_;
}

std::string Mg400Robot::fault_report(std::chrono::milliseconds timeout) const {
  std::unique_lock lock(state_mutex_);
  state_changed_.wait_for(lock, timeout, [this] { return !fault_.empty() && fault_report_done_; });
  return fault_;
}

bool Mg400Robot::fault_is_alarm() const {
  std::lock_guard lock(state_mutex_);
  return fault_is_alarm_;
}

void Mg400Robot::trigger_fault(const std::string& reason) {
  const bool alarm = in_alarm(newest_packet());
  {
    std::lock_guard lock(state_mutex_);
    if (!fault_.empty()) return;
    fault_ = reason;
    fault_is_alarm_ = alarm;
    motion_.reset();
  }
  state_changed_.notify_all();
  const std::string why = client_->send_stop(std::chrono::milliseconds(150));
  fault_stop_sent_ = why.empty();
  std::string more;
  if (!why.empty()) more += fmt::format(" (and the stop could not be sent: {})", why);
  if (alarm) {
    try {
      more += "; " + alarm_ids_text();
    } catch (const std::exception& e) {
      more += fmt::format("; {}", e.what());
    }
  }
  {
    std::lock_guard lock(state_mutex_);
    fault_ += more;
    fault_report_done_ = true;
  }
  state_changed_.notify_all();
}

std::string Mg400Robot::check_links() const {
  if (std::string why = client_->feedback_error(); !why.empty()) return why;
  const std::optional<FeedbackSample> sample = client_->latest_feedback();
  if (sample) {
    const auto age = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - sample->received);
    if (age > silence_limit_) {
      const std::size_t partial = client_->feedback_partial_bytes();
      return fmt::format("feedback silent for {} ms (limit {} ms for {} ms packets){}", age.count(),
                         silence_limit_.count(), config_.feedback_period.count(),
                         partial > 0 ? fmt::format(": short packet, {} of {} bytes", partial, kFeedbackPacketBytes)
                                     : std::string());
    }
    const FeedbackPacket& p = sample->packet;
    if (in_alarm(p)) {
      return fmt::format("robot in alarm: {}{}", robot_mode_name(static_cast<long long>(p.robot_mode)),
                         p.error ? ", ErrorStatus set" : "");
    }
    // A mode c2f does not move in, or EnableStatus 0, in two consecutive packets (one packet
    // of a transition, e.g. around a ResetRobot, is not a fault).
    if (sample->sequence != last_state_sequence_) {
      last_state_sequence_ = sample->sequence;
      const std::string why = state_refusal(static_cast<long long>(p.robot_mode), p.enabled);
      bad_state_packets_ = why.empty() ? 0 : bad_state_packets_ + 1;
      if (bad_state_packets_ >= 2) return why;
    }
  }
  {
    std::lock_guard lock(state_mutex_);
    if (motion_ && Clock::now() > motion_->deadline) {
      std::string hint;
      if (sample && !sample->packet.queue_running) {
        hint =
            "; the motion queue is stopped (feedback RunQueuedCmd 0): after an alarm it needs Continue "
            "(--clear-error / --recover)";
      }
      return fmt::format("move to {} did not arrive in time (pose {}){}", describe(motion_->target),
                         sample ? describe(from_wire(sample->packet.tool_actual)) : std::string("unknown"), hint);
    }
  }
  return client_->probe_connections();
}

void Mg400Robot::watchdog_loop() {
  while (!stop_watchdog_) {
    if (fault().empty()) {
      if (const std::string why = check_links(); !why.empty()) trigger_fault(why);
      std::lock_guard lock(state_mutex_);
      update_motion_locked();
    }
    std::this_thread::sleep_for(config_.watchdog_period);
  }
}

}  // namespace c2f::robot::mg400
