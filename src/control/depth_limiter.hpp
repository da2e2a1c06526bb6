#pragma once
// The safety limiter of the tactile pusher: however the servo and the forward step add up, the
// dome never advances into an object that does not give way. The tactile image saturates at its
// full-scale depth (5 mm), so a blocked object (jammed on a wall, a neighbour, the box's edge)
// would otherwise read a constant 5 mm while the forward step (3 mm) outruns the servo's
// largest retreat (its 2 mm clamp) and the dome sinks in by ~1 mm a step until the robot faults.
#include "control/sensor_move.hpp"

namespace c2f::control {

struct DepthLimits {
  /// Below this measured depth the move is left as the servo commands it (m).
  double taper_start_m = 0.0025;
  /// At and beyond this depth the move has no forward step and its normal part retreats the dome
  /// to `retreat_to_m` (m). Must exceed taper_start_m and stay below the image's full scale.
  double limit_m = 0.0035;
  /// The depth a retreat aims at (m): the servo's reference.
  double retreat_to_m = 0.0015;
};

/// What the limiter did to a move.
struct LimitedMove {
  SensorMove move;
  /// The measured depth was at or past the limit: the move retreats (the contact is excessive).
  bool over_limit = false;
};

/// `move` with its advance into the object capped by the measured contact depth `depth_m`:
/// unchanged below taper_start_m; between taper_start_m and limit_m the forward step shrinks
/// linearly to 0 and a pressing normal correction is dropped; at or past limit_m the forward
/// step is 0 and the normal part is at most -(depth - retreat_to_m), a retreat. Lateral and yaw
/// are kept. A forward step that is negative (a back-off) is never changed. Throws std::invalid_argument unless
/// 0 <= retreat_to_m < taper_start_m < limit_m.
LimitedMove limit_depth(const SensorMove& move, double depth_m, const DepthLimits& limits);

}  // namespace c2f::control
