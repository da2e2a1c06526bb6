#pragma once
// Vision for the skills: one look through the eye-in-hand camera, the blob nearest the image
// centre, its rectangle on the plane of the object's top (perception/localisation.hpp).
#include <optional>
#include <string>

#include "perception/localisation.hpp"
#include "robot/robot.hpp"

namespace c2f::nodes {

/// The camera's height above the table for the end effector at `X_TableFlange`.
double camera_height_m(const robot::CameraCalibration& camera, const geometry::Pose4& X_TableFlange);

/// One observation with the top plane at `top_height_m`; nullopt (and `why`) when no object is
/// seen or it is cut by the image border. In the second case `cut_part_centre_Table` (if given)
/// receives the centre of the part in view (visible_part_centre), where the camera can look from
/// to see the object whole; it is reset otherwise.
std::optional<perception::ObjectObservation> observe_object(robot::Robot& robot, double top_height_m,
                                                            std::string* why = nullptr,
                                                            double* apparent_size_px = nullptr,
                                                            std::optional<Eigen::Vector2d>* cut_part_centre_Table = nullptr);

/// The centroid of `blob` (as seen with the end effector at `X_TableFlange`) on the plane
/// z = `plane_height_m`, table frame, m; nullopt when its ray misses the plane (the camera is
/// below it). For a blob cut by the image border this is the centre of the part in view: inside
/// the (convex) outline, so every point of the outline lies within its diameter of it, and a
/// camera moved above it sees the whole outline when that diameter is under the view's half-width.
std::optional<Eigen::Vector2d> visible_part_centre(const perception::Blob& blob, const robot::CameraCalibration& camera,
                                                   const geometry::Pose4& X_TableFlange, double plane_height_m);

/// The end-effector pose that puts the camera straight above `p_Table` with the flange at
/// height `z_m` and rotation `r_rad`.
geometry::Pose4 flange_above(const robot::CameraCalibration& camera, const Eigen::Vector2d& p_Table, double z_m,
                             double r_rad);

}  // namespace c2f::nodes
