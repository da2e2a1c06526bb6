#pragma once
// The continuous pushing mode's motion (Lloyd & Lepora's velocity-controlled pusher): the
// constant flange twist that realises one SensorMove in a control period, and, the other way,
// the SensorMove the arm actually made between two flange poses.
#include <Eigen/Core>

#include "control/sensor_move.hpp"
#include "geometry/pose.hpp"

namespace c2f::control {

/// A constant velocity of the flange in the table frame: m/s along x, y, z and rad/s about z
/// (the rate of the end effector's r).
struct FlangeTwist {
  double vx_m_s = 0;
  double vy_m_s = 0;
  double vz_m_s = 0;
  double wr_rad_s = 0;
};

/// The part `fraction` (>= 0) of `move` clamped by `clamps`: each component of
/// clamp_move(move, clamps) times `fraction`. A continuous pusher renewing its command every
/// period T covers this fraction T / T_step of the move a discrete step makes in T_step, so the
/// speed and the corrections per distance pushed do not depend on T.
SensorMove fraction_of_move(const SensorMove& move, const SensorMoveClamps& clamps, double fraction);

/// The flange twist that, held for `period_s` from `X_TableFlange`, ends exactly at
/// compose_sensor_move(X_TableFlange, p_FlangeSensor_m, move, clamps): the flange travels the
/// same straight line, with r changing uniformly, that move_linear takes to that target, so the
/// dome's centre ends at the discrete move's end and follows its path in between. z is kept
/// (vz = 0). Throws std::invalid_argument unless `period_s` > 0 and finite.
FlangeTwist flange_twist_for_move(const geometry::Pose4& X_TableFlange, const Eigen::Vector2d& p_FlangeSensor_m,
                                  const SensorMove& move, const SensorMoveClamps& clamps, double period_s);

/// The move the sensor made from the flange pose `X_TableFlange_from` to `X_TableFlange_to`,
/// in the sensor frame S at the start: forward_m and lateral_m are the dome centre's
/// displacement along x_S and y_S, yaw_rad the change of r (unwrapped), normal_m 0. Height is
/// ignored. compose_sensor_move(from, p, sensor_move_between(from, to, p), {}) is `to` in x, y, r.
SensorMove sensor_move_between(const geometry::Pose4& X_TableFlange_from, const geometry::Pose4& X_TableFlange_to,
                               const Eigen::Vector2d& p_FlangeSensor_m);

}  // namespace c2f::control
