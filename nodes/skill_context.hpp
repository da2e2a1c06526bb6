#pragma once
// What every skill node shares: the robot (none when a tree is only validated), the event sink,
// the workspace limits, and the last failure reason (for reports).
#include <memory>
#include <string>

#include "geometry/pose.hpp"
#include "nodes/skill_events.hpp"
#include "robot/robot.hpp"

namespace c2f::nodes {

/// The horizontal reach of the arm about the base axis (MG400: 170..440 mm), and the table
/// region where objects may be pushed. A target outside fails the skill at once.
struct SkillWorkspace {
  double radius_min_m = 0.17;
  double radius_max_m = 0.44;
  double x_min_m = 0.12, x_max_m = 0.48, y_min_m = -0.20, y_max_m = 0.20;

  /// Empty when the object position `p` can be pushed to; otherwise why not (mm).
  std::string check_target(const geometry::Pose2& p, double sensor_reach_m) const;
  /// Whether the flange at `X_TableFlange` lies within the arm's horizontal reach.
  bool reaches(const geometry::Pose4& X_TableFlange) const;
};

struct SkillContext {
  /// Not owned; null when the tree is only loaded (validate, nodes): the skills then fail at
  /// their first tick with "no robot backend".
  robot::Robot* robot = nullptr;
  /// Not owned; may be null.
  SkillEventSink* events = nullptr;
  SkillWorkspace workspace;
  /// Where models/ lives (for the learned estimators).
  std::string models_dir = "models";
  /// "Skill: reason" of the most recent failure, for the run report.
  std::string last_failure;
};

}  // namespace c2f::nodes
