#include "control/depth_limiter.hpp"

#include <algorithm>
#include <stdexcept>

namespace c2f::control {

LimitedMove limit_depth(const SensorMove& move, double depth_m, const DepthLimits& limits) {
  if (!(limits.retreat_to_m >= 0 && limits.retreat_to_m < limits.taper_start_m &&
        limits.taper_start_m < limits.limit_m)) {
    throw std::invalid_argument("DepthLimits: need 0 <= retreat_to_m < taper_start_m < limit_m");
  }
  LimitedMove out{move, false};
  if (depth_m < limits.taper_start_m) return out;
  if (depth_m >= limits.limit_m) {
    out.over_limit = true;
    out.move.forward_m = std::min(move.forward_m, 0.0);
    out.move.normal_m = std::min(move.normal_m, -(depth_m - limits.retreat_to_m));
    return out;
  }
  const double share = (limits.limit_m - depth_m) / (limits.limit_m - limits.taper_start_m);
  if (move.forward_m > 0) out.move.forward_m = move.forward_m * share;
  out.move.normal_m = std::min(move.normal_m, 0.0);
  return out;
}

}  // namespace c2f::control
