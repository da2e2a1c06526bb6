#include "robot/mg400/mg400_robot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "geometry/angles.hpp"
#include "geometry/units.hpp"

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

}  // namespace

Mg400Robot::Mg400Robot(Mg400Config config, std::unique_ptr<camera::EyeInHandCamera> camera,
                       std::unique_ptr<camera::TactipSensor> tactile)
    : config_(std::move(config)), camera_(std::move(camera)), tactile_(std::move(tactile)), start_(Clock::now()) {
  if (const std::string why = config_.limits.validate(); !why.empty()) {
    throw std::invalid_argument("MG400 safety limits: " + why);
  }
  if (config_.speed_factor_percent < 1 || config_.speed_factor_percent > 100) {
    throw std::invalid_argument(fmt::format("MG400 speed factor {} must be in 1..100", config_.speed_factor_percent));
  }
  if (!(config_.full_scale_linear_speed_m_s > 0)) {
    throw std::invalid_argument("MG400 full-scale linear speed must be > 0");
  }
  client_ = std::make_unique<Mg400Client>(config_.endpoint, config_.timeouts);
  const std::string where = config_.endpoint.host;
  if (config_.clear_error_on_start) client_->clear_error();
  const long long mode = client_->robot_mode();
  if (mode == static_cast<long long>(RobotModeValue::kError)) {
    throw std::runtime_error(fmt::format(
        "MG400 at {} is in alarm ({}): clear the cause, then ClearError (or start with --clear-error)", where,
        robot_mode_name(mode)));
  }
  client_->enable_robot();
  client_->speed_factor(config_.speed_factor_percent);
  last_pose_ = from_wire(client_->get_pose());

  // The first feedback packet, so that proprioception and the silence watchdog start valid.
  const auto deadline = Clock::now() + config_.timeouts.connect;
  while (!client_->latest_feedback()) {
    if (const std::string why = client_->feedback_error(); !why.empty()) throw ConnectionError(why, false);
    if (Clock::now() > deadline) {
      throw ConnectionError(fmt::format("MG400 at {}:{}: no feedback packet within {} ms", where,
                                        config_.endpoint.feedback_port, config_.timeouts.connect.count()),
                            true);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  watchdog_ = std::thread([this] { watchdog_loop(); });
}

Mg400Robot::~Mg400Robot() { shutdown(); }

void Mg400Robot::shutdown() {
  if (shut_down_) return;
  shut_down_ = true;
  stop_watchdog_ = true;
  if (watchdog_.joinable()) watchdog_.join();
  if (client_) {
    if (fault().empty()) {
      try {
        client_->disable_robot();
      } catch (const std::exception&) {
        // Closing anyway: the controller disables a robot whose TCP client went away.
      }
    }
    client_->close();
  }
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
  const geometry::Pose4 from = end_effector_pose();
  if (std::string why = config_.limits.check_speed(speed_m_s); !why.empty()) return CommandResult::refused(why);
  std::string why = linear ? config_.limits.check_segment(from, target) : config_.limits.check_pose(target);
  if (!why.empty()) return CommandResult::refused(why);

  const int ratio = std::clamp(
      static_cast<int>(std::ceil(100.0 * speed_m_s / config_.full_scale_linear_speed_m_s - 1e-9)), 1, 100);
  const std::array<double, 4> w = to_wire(target);
  const std::string command = linear ? format_movl(w[0], w[1], w[2], w[3], ratio) : format_movj(w[0], w[1], w[2], w[3], ratio);
  const double distance_m = (target.position() - from.position()).norm();
  const double nominal_s = distance_m / speed_m_s;
  const auto sent = Clock::now();
  {
    // Marked before sending, so that a packet from before the command never counts as arrival.
    std::lock_guard lock(state_mutex_);
    motion_ = Motion{target, sent,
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
  if (!sample || sample->received <= motion_->sent) return;
  const FeedbackPacket& p = sample->packet;
  const geometry::Pose4 actual = from_wire(p.tool_actual);
  const bool at_target =
      (actual.position() - motion_->target.position()).norm() <= config_.arrival_tolerance_m &&
      std::abs(geometry::wrap_angle(actual.r_rad - motion_->target.r_rad)) <= config_.arrival_tolerance_rad;
  if (at_target && !p.running && p.robot_mode != static_cast<std::uint64_t>(RobotModeValue::kRunning)) {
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

void Mg400Robot::trigger_fault(const std::string& reason) {
  {
    std::lock_guard lock(state_mutex_);
    if (!fault_.empty()) return;
    fault_ = reason;
    motion_.reset();
  }
  state_changed_.notify_all();
  const std::string why = client_->send_stop(std::chrono::milliseconds(150));
  fault_stop_sent_ = why.empty();
  if (!why.empty()) {
    std::lock_guard lock(state_mutex_);
    fault_ += fmt::format(" (and the stop could not be sent: {})", why);
  }
}

std::string Mg400Robot::check_links() const {
  if (std::string why = client_->feedback_error(); !why.empty()) return why;
  const std::optional<FeedbackSample> sample = client_->latest_feedback();
  if (sample) {
    const auto age = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - sample->received);
    if (age > config_.feedback_silence_limit) {
      const std::size_t partial = client_->feedback_partial_bytes();
      return fmt::format("feedback silent for {} ms (limit {} ms){}", age.count(), config_.feedback_silence_limit.count(),
                         partial > 0 ? fmt::format(": short packet, {} of {} bytes", partial, kFeedbackPacketBytes)
                                     : std::string());
    }
    const FeedbackPacket& p = sample->packet;
    if (p.robot_mode == static_cast<std::uint64_t>(RobotModeValue::kError) || p.error) {
      return fmt::format("robot in alarm: {}{}", robot_mode_name(static_cast<long long>(p.robot_mode)),
                         p.error ? ", ErrorStatus set" : "");
    }
  }
  {
    std::lock_guard lock(state_mutex_);
    if (motion_ && Clock::now() > motion_->deadline) {
      return fmt::format("move to {} did not arrive in time (pose {})", describe(motion_->target),
                         sample ? describe(from_wire(sample->packet.tool_actual)) : std::string("unknown"));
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
