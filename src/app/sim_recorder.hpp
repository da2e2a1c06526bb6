#pragma once
// The skills' reports during a simulated `c2f run`, with the ground truth the harness adds: the
// rows go to the trial database (when logging), the objects' paths to the picture and video,
// and each object's travel to the subtree that pushed it (`moved_by`).
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "app/skill_event_rows.hpp"
#include "db/trial_logger.hpp"
#include "nodes/skill_events.hpp"
#include "sim/sim_robot.hpp"

namespace c2f::app {

class SimRecorder final : public nodes::SkillEventSink {
 public:
  /// `robot` must outlive the recorder.
  explicit SimRecorder(const sim::SimRobot& robot) : robot_(robot) {}
  /// Where the rows go from now on (nullptr: nowhere).
  void set_logger(db::TrialLogger* logger) { logger_ = logger; }

  /// A point of an object's true path, with the stage of the push that reported it.
  struct Point {
    std::size_t object;
    Eigen::Vector2d p;
    int stage;
  };

  void on_skill_event(const nodes::SkillEventRecord& e) override;
  /// Logged with the ground truth of the object nearest to the estimate.
  void on_localisation(const nodes::LocalisationRecord& l) override;
  void on_push_sample(const nodes::PushSampleRecord& s) override;

  const std::vector<Point>& trail() const { return trail_; }
  /// The subtree (the pushing node's path without its last element) whose pushes moved object
  /// `i` farthest (ground truth); nullopt when no push moved it.
  std::optional<std::string> moved_by(std::size_t i) const;
  std::int64_t pushes() const { return pushes_; }

 private:
  std::size_t nearest_object(const Eigen::Vector2d& p) const;
  /// Adds each object's ground-truth travel since the last push sample to the pushing subtree.
  void note_movement(const std::string& node_path);

  const sim::SimRobot& robot_;
  db::TrialLogger* logger_ = nullptr;
  std::vector<std::optional<Eigen::Vector2d>> last_pose_;
  std::vector<std::map<std::string, double>> travel_;
  SkillEventRows rows_;
  std::vector<Point> trail_;
  std::int64_t pushes_ = 0;
};

}  // namespace c2f::app
