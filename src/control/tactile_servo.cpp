#include "control/tactile_servo.hpp"

namespace c2f::control {

ServoCorrection TactileServo::update(double depth_m, double angle_rad, double dt_s) {
  ServoCorrection c;
  c.normal_m = depth_pid_.update(params_.reference_depth_m - depth_m, dt_s);
  c.yaw_rad = angle_pid_.update(angle_rad, dt_s);
  return c;
}

void TactileServo::reset() {
  depth_pid_.reset();
  angle_pid_.reset();
}

}  // namespace c2f::control
