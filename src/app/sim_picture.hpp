#pragma once
// The overview picture of a simulated run (`--plot`, `c2f demo`'s demo.png, each `--video`
// frame): the cell, each object's true path coloured by stage, each object's target, a caption.
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "app/sim_recorder.hpp"
#include "geometry/pose.hpp"
#include "sim/overview_renderer.hpp"
#include "sim/sim_robot.hpp"

namespace c2f::app {

/// The overview with the paths in `trail` (the stage colours of `c2f db plot`) and the targets
/// (one per object, nullopt: none). Every stage has a legend entry, so a video's frames keep one
/// size; the title names the robot's realism profile.
cv::Mat render_picture(const sim::SimRobot& robot, const std::vector<SimRecorder::Point>& trail,
                       const std::vector<std::optional<geometry::Pose2>>& targets, const sim::OverviewCaption& caption);

}  // namespace c2f::app
