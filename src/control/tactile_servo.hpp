#pragma once
// Tactile servoing (Lloyd & Lepora): keep the sensor pressed a few millimetres into the object's
// surface and square to it, from the contact pose the tactile estimator reads.
#include "control/pid.hpp"

namespace c2f::control {

/// Corrections in the sensor frame S (robot/calibration.hpp): `normal_m` along +x_S (positive =
/// press further in), `yaw_rad` about +z_S (positive = turn left).
struct ServoCorrection {
  double normal_m = 0;
  double yaw_rad = 0;
};

struct TactileServoParams {
  /// Contact depth the servo holds, metres.
  double reference_depth_m = 0.002;
  /// Error = reference depth - depth (m) → normal correction (m).
  PidGains depth{.kp = 0.5, .ki = 0, .kd = 0, .error_clamp = 0.005};
  /// Error = surface angle - 0 (rad) → yaw correction (rad).
  PidGains angle{.kp = 0.5, .ki = 0, .kd = 0, .error_clamp = 0.8};
};

/// The servo's state is its two PIDs; one update per discrete pushing step.
class TactileServo {
 public:
  TactileServo() : TactileServo(TactileServoParams{}) {}
  explicit TactileServo(const TactileServoParams& params)
      : params_(params), depth_pid_(params.depth), angle_pid_(params.angle) {}

  /// `depth_m`: contact depth along x_S; `angle_rad`: the surface angle alpha (rotation about z_S
  /// from x_S to the surface's inward normal). Turning the sensor by +alpha squares it to the
  /// surface, so positive gains give yaw of the sign of alpha.
  ServoCorrection update(double depth_m, double angle_rad, double dt_s);
  void reset();

  const TactileServoParams& params() const { return params_; }

 private:
  TactileServoParams params_;
  Pid depth_pid_;
  Pid angle_pid_;
};

}  // namespace c2f::control
