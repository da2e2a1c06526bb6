#pragma once
// The real Dobot MG400 behind the Robot interface. SI units and the table frame inside;
// millimetres, degrees and the robot base frame on the wire.
//
// Start-up: connect the three ports, RobotMode() (refuse to start in alarm), EnableRobot(),
// SpeedFactor(n), wait for the first feedback packet. A move is one MovL with a SpeedL ratio;
// arrival is read from the feedback stream (actual tool pose within tolerance of the target and
// RunningStatus clear). A watchdog thread turns any fault (connection lost, error reply, alarm
// mode 9, feedback silent longer than the limit, a move that does not arrive in time) into
// fault() and sends the arm a stop (ResetRobot(): stop and clear the motion queue) at once.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "robot/camera/eye_in_hand_camera.hpp"
#include "robot/camera/tactip_sensor.hpp"
#include "robot/mg400/mg400_client.hpp"
#include "robot/mg400/safety.hpp"
#include "robot/robot.hpp"

namespace c2f::robot::mg400 {

struct Mg400Config {
  Mg400Endpoint endpoint;
  ClientTimeouts timeouts;
  SafetyLimits limits;
  /// Height of the table surface in the robot base frame: z_table = z_base - table_z_in_base_m.
  double table_z_in_base_m = 0.0;
  /// Linear speed at SpeedL=100 with SpeedFactor 100 (measure it on your arm; README).
  double full_scale_linear_speed_m_s = 1.0;
  /// Global SpeedFactor sent at start-up (1..100).
  int speed_factor_percent = 100;
  /// Send ClearError() before enabling (otherwise a robot in alarm refuses to start).
  bool clear_error_on_start = false;
  double arrival_tolerance_m = 0.5e-3;
  double arrival_tolerance_rad = 0.5 * 3.14159265358979323846 / 180.0;
  /// Feedback older than this is a fault (the protocol streams every 8 ms).
  std::chrono::milliseconds feedback_silence_limit{100};
  /// A move that has not arrived after its nominal duration times 1.5 plus this is a fault.
  std::chrono::milliseconds move_timeout_margin{2000};
  /// How often the watchdog checks the links.
  std::chrono::milliseconds watchdog_period{5};
};

class Mg400Robot final : public Robot {
 public:
  /// Connects and enables the arm. Throws ConnectionError / ProtocolError / CommandError, or
  /// std::runtime_error for a robot in alarm, with a message naming the endpoint.
  Mg400Robot(Mg400Config config, std::unique_ptr<camera::EyeInHandCamera> camera = nullptr,
             std::unique_ptr<camera::TactipSensor> tactile = nullptr);
  ~Mg400Robot() override;
  Mg400Robot(const Mg400Robot&) = delete;
  Mg400Robot& operator=(const Mg400Robot&) = delete;

  // Robot
  CommandResult move_linear(const geometry::Pose4& target, double speed_m_s) override;
  /// Refused: the MG400 TCP/IP interface has no Cartesian velocity command.
  CommandResult move_velocity(const Twist4& twist) override;
  void stop() override;
  bool is_moving() const override;
  geometry::Pose4 end_effector_pose() const override;
  cv::Mat camera_image() override;
  CameraCalibration camera_calibration() const override;
  cv::Mat tactile_image() override;
  TactileCalibration tactile_calibration() const override;
  double now_s() const override;
  std::string fault() const override;

  /// Joint-interpolated move (MovJ): not a straight line, for large repositioning only.
  CommandResult move_joint(const geometry::Pose4& target, double speed_m_s);
  /// Waits (wall clock) until the current move arrives, a fault, or `timeout`; true on arrival.
  bool wait_until_arrived(std::chrono::milliseconds timeout);
  /// True once a stop has been sent to the controller because of a fault.
  bool fault_stop_sent() const { return fault_stop_sent_.load(); }
  /// Disables the arm and closes the connections (also done by the destructor).
  void shutdown();

  const Mg400Config& config() const { return config_; }
  Mg400Client& client() { return *client_; }

  /// Wire <-> SI conversions, exposed for tests: base frame mm/deg <-> table frame SI.
  geometry::Pose4 from_wire(const std::array<double, 4>& xyzr) const;
  std::array<double, 4> to_wire(const geometry::Pose4& pose) const;

 private:
  CommandResult send_move(bool linear, const geometry::Pose4& target, double speed_m_s);
  /// Records the first fault and sends a stop (ResetRobot) once.
  void trigger_fault(const std::string& reason);
  void watchdog_loop();
  /// Under state_mutex_: updates arrival from the newest feedback.
  void update_motion_locked() const;
  std::string check_links() const;

  Mg400Config config_;
  std::unique_ptr<Mg400Client> client_;
  std::unique_ptr<camera::EyeInHandCamera> camera_;
  std::unique_ptr<camera::TactipSensor> tactile_;
  std::chrono::steady_clock::time_point start_;

  mutable std::mutex state_mutex_;
  mutable std::condition_variable state_changed_;
  struct Motion {
    geometry::Pose4 target;
    std::chrono::steady_clock::time_point sent;
    std::chrono::steady_clock::time_point deadline;
  };
  mutable std::optional<Motion> motion_;
  geometry::Pose4 last_pose_;
  std::string fault_;
  std::atomic<bool> fault_stop_sent_{false};
  std::atomic<bool> stop_watchdog_{false};
  bool shut_down_ = false;
  std::thread watchdog_;
};

}  // namespace c2f::robot::mg400
