#pragma once
// When each pushing stage is done (paper Fig. 5). Inputs are estimates (object centre from the
// sensor pose and the object's size from vision), never ground truth. Table frame, metres.
#include <Eigen/Core>

#include "geometry/pose.hpp"

namespace c2f::control {

/// Stage 1: the object's centre is within `radius_m` of the target position.
bool stage1_done(const Eigen::Vector2d& p_objectCentre, const Eigen::Vector2d& p_target, double radius_m);

/// Stage 1's other end: the push is carrying the object past the target, so pushing on cannot
/// bring it within the radius; its distance to the target (`distance_m`) has grown more than
/// `margin_m` beyond the smallest seen so far (`closest_distance_m`). Stage 2 then takes over.
bool stage1_passing_target(double distance_m, double closest_distance_m, double margin_m);

/// Signed distance (m) of a point from the line through `target` along `target.theta_rad`;
/// positive on the line's left (the side of +90° from the target orientation).
double signed_distance_to_target_line(const Eigen::Vector2d& p, const geometry::Pose2& target);

/// Distance (m) still to go along `push_direction_rad` from `p_objectCentre` to the line
/// through `target` along its orientation; negative once past it. Infinite when the push runs
/// parallel to the line (within 1e-6 of it).
double remaining_to_target_line(const Eigen::Vector2d& p_objectCentre, const geometry::Pose2& target,
                                double push_direction_rad);

/// Stage 2: the object's centre has reached the target line along the push: the distance still to
/// go is below `tolerance_m` (an estimate already past the line counts as reached).
bool stage2_done(const Eigen::Vector2d& p_objectCentre, const geometry::Pose2& target, double push_direction_rad,
                 double tolerance_m);

/// Distance (m) still to go along the push line from the object's centre to the target,
/// measured along `push_direction_rad` (table frame); negative once past the target.
double remaining_along_push_line(const Eigen::Vector2d& p_objectCentre, const Eigen::Vector2d& p_target,
                                 double push_direction_rad);

/// Stage 3: the object's centre has reached the target along the push line (remaining distance
/// below `tolerance_m`, overshoot included).
bool stage3_done(const Eigen::Vector2d& p_objectCentre, const Eigen::Vector2d& p_target, double push_direction_rad,
                 double tolerance_m);

/// Single-stage pusher (the paper's baseline, Lloyd & Lepora): the estimated object centre is
/// within `tolerance_m` of the target position.
bool single_stage_done(const Eigen::Vector2d& p_objectCentre, const Eigen::Vector2d& p_target, double tolerance_m);

}  // namespace c2f::control
