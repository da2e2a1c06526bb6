#pragma once
// When each pushing stage is done (paper Fig. 5). Inputs are estimates (object centre from the
// sensor pose and the object's size from vision), never ground truth. Table frame, metres.
#include <Eigen/Core>

#include "geometry/pose.hpp"

namespace c2f::control {

/// Stage 1: the object's centre is within `radius_m` of the target position.
bool stage1_done(const Eigen::Vector2d& p_objectCentre, const Eigen::Vector2d& p_target,
                 double radius_m);

/// Signed distance (m) of a point from the line through `target` along `target.theta_rad`;
/// positive on the line's left (the side of +90° from the target orientation).
double signed_distance_to_target_line(const Eigen::Vector2d& p, const geometry::Pose2& target);

/// Stage 2: the object's centre has reached the target line: its signed distance is within
/// `tolerance_m` of 0 or has changed sign since the previous step (`previous_signed_distance_m`).
bool stage2_done(double previous_signed_distance_m, double signed_distance_m, double tolerance_m);

/// Distance (m) still to go along the push line from the object's centre to the target,
/// measured along `push_direction_rad` (table frame); negative once past the target.
double remaining_along_push_line(const Eigen::Vector2d& p_objectCentre,
                                 const Eigen::Vector2d& p_target, double push_direction_rad);

/// Stage 3: the object's centre has reached the target along the push line (remaining distance
/// below `tolerance_m`, overshoot included).
bool stage3_done(const Eigen::Vector2d& p_objectCentre, const Eigen::Vector2d& p_target,
                 double push_direction_rad, double tolerance_m);

/// Single-stage pusher (the paper's baseline, Lloyd & Lepora): the end effector is within
/// `tolerance_m` of the target position.
bool single_stage_done(const Eigen::Vector2d& p_endEffector, const Eigen::Vector2d& p_target,
                       double tolerance_m);

}  // namespace c2f::control
