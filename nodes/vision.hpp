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
/// seen or it is cut by the image border.
std::optional<perception::ObjectObservation> observe_object(robot::Robot& robot, double top_height_m,
                                                            std::string* why = nullptr,
                                                            double* apparent_size_px = nullptr);

/// The end-effector pose that puts the camera straight above `p_Table` with the flange at
/// height `z_m` and rotation `r_rad`.
geometry::Pose4 flange_above(const robot::CameraCalibration& camera, const Eigen::Vector2d& p_Table, double z_m,
                             double r_rad);

}  // namespace c2f::nodes
