#pragma once
// The tactile pushing step (Lloyd & Lepora, paper Fig. 3), shared by every pushing skill: read
// the tactile image, estimate the contact pose, and command one discrete move in the sensor
// frame: forward step + normal correction (PID on depth) + yaw correction (PID on the contact
// angle) + lateral move toward the contact offset a PID on the target bearing asks for, each
// clamped. Loss of contact is recovered
// by advancing gently along the heading; beyond a distance budget the push fails.
#include <memory>
#include <optional>
#include <string>

#include "control/sensor_move.hpp"
#include "control/tactile_servo.hpp"
#include "control/target_alignment.hpp"
#include "perception/tactile_estimator.hpp"
#include "robot/robot.hpp"

namespace c2f::nodes {

struct PusherParams {
  /// Forward step per discrete move along x_S, and the speed of each move.
  double forward_step_m = 0.003;
  double move_speed_m_s = 0.05;
  control::TactileServoParams servo{.reference_depth_m = 0.0015,
                                    .depth = {.kp = 0.5, .error_clamp = 0.004},
                                    .angle = {.kp = 0.6, .error_clamp = 0.8}};
  /// Bearing (rad) → the contact offset to hold along the face (m).
  control::PidGains alignment{.kp = 0.09, .error_clamp = 0.8};
  /// The largest contact offset from the face's centre (m); the skill sets it from the face.
  double max_contact_offset_m = 0.008;
  control::SensorMoveClamps clamps{.forward_m = 0.004, .normal_m = 0.002, .lateral_m = 0.002, .yaw_rad = 0.12};
  /// Without contact, advance this much per move, at most `recover_distance_m` in total.
  double recover_step_m = 0.002;
  double recover_distance_m = 0.02;
  /// Pushing steps before the skill gives up.
  int max_steps = 800;
};

/// What the sensor reads before a move: its pose (table frame) and the contact.
struct PushReading {
  geometry::Pose2 X_TableSensor;
  perception::ContactPose contact;
};

class TactilePusher {
 public:
  TactilePusher(PusherParams params, std::unique_ptr<perception::TactileEstimator> estimator);

  const PusherParams& params() const { return params_; }
  /// Resets the PIDs, the contact-loss budget and the contact offset (call at the start of a
  /// push, with the sensor on the face's centre).
  void reset();
  /// How far the contact lies from the face's centre along y_S (m): the sideways moves made in
  /// contact since reset() or set_contact_offset_m(), plus the slide of the face under the dome
  /// as the object turns (control::contact_offset_after_turn_m, from the face normal's heading
  /// change between readings).
  double contact_offset_m() const { return offset_m_; }
  void set_contact_offset_m(double offset_m) { offset_m_ = offset_m; }
  /// Sets the pushed face: its distance from the object's centre (m, from vision), the largest
  /// contact offset, and the target-alignment gain that reaches it at a bearing of
  /// `full_bearing_rad` (a narrow face gets a proportionally gentler gain).
  void set_face(double half_extent_m, double max_offset_m, double full_bearing_rad);
  /// The current reading, and the contact offset brought up to date with the object's turn since
  /// the last reading in contact. Precondition: the arm is still.
  PushReading sense(robot::Robot& robot);
  /// Commands the next move from `reading`, aiming the target bearing (measured from the sensor
  /// heading) at 0, with a forward step of at most `forward_limit_m`. Returns an error text when
  /// the push must fail (contact lost for good, move refused, step budget spent), else empty.
  std::string step(robot::Robot& robot, const PushReading& reading, double bearing_rad, double forward_limit_m);
  /// Backs the sensor straight off the object by `distance_m`; returns a refusal or empty.
  std::string back_off(robot::Robot& robot, double distance_m) const;
  int steps() const { return steps_; }

 private:
  PusherParams params_;
  std::unique_ptr<perception::TactileEstimator> estimator_;
  control::TactileServo servo_;
  control::TargetAlignment alignment_;
  double lost_distance_m_ = 0;
  double offset_m_ = 0;
  double half_extent_m_ = 0;
  /// The pushed face's inward normal (table frame, rad) at the last reading in contact.
  std::optional<double> last_face_normal_rad_;
  int steps_ = 0;
  double last_time_s_ = -1;
};

/// The estimator a node's `tactile` port names ("geometric" or "learned"), models from `models_dir`.
std::unique_ptr<perception::TactileEstimator> make_estimator(const std::string& name, const std::string& models_dir);

}  // namespace c2f::nodes
