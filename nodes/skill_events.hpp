#pragma once
// How skills report what they do, without depending on the database: the backend connects a
// sink (e.g. to db::TrialLogger) and may add ground truth there. All values SI, table frame.
#include <optional>
#include <string>

#include "geometry/pose.hpp"

namespace c2f::nodes {

/// A skill's lifecycle event: kind is "start", "success", "failure" or "halted".
struct SkillEventRecord {
  double time_s = 0;
  std::string node_path;
  std::string skill;  ///< the node type, e.g. "PushStage1"
  std::string kind;
  std::string details;  ///< the failure reason, or a short summary
};

/// A vision estimate of the object: "coarse" (CoarseReach), "relocalise", "check" (ObjectAtPose).
struct LocalisationRecord {
  double time_s = 0;
  std::string node_path;
  std::string kind;
  geometry::Pose2 estimate;
  double length_m = 0, width_m = 0;
};

/// One pushing step: the stage (1, 2, 3; 0 for the single-stage pusher), the end-effector pose
/// commanded from, the estimated object centre, and the contact read from the tactile image.
struct PushSampleRecord {
  double time_s = 0;
  std::string node_path;
  int stage = 0;
  geometry::Pose4 end_effector;
  geometry::Pose2 object_estimate;
  bool in_contact = false;
  double contact_depth_m = 0;
  double contact_angle_rad = 0;
};

class SkillEventSink {
 public:
  virtual ~SkillEventSink() = default;
  virtual void on_skill_event(const SkillEventRecord& event) = 0;
  virtual void on_localisation(const LocalisationRecord& localisation) = 0;
  virtual void on_push_sample(const PushSampleRecord& sample) = 0;
};

}  // namespace c2f::nodes
