#pragma once
// CoarseReach's vision="learned" loop (paper §III.B, Fig. 2; docs/design.md §7): move the camera
// above look_from, then repeat {image -> perception::CoarseReachPlanner::step -> one straight move
// to the target it returns}: model f down through region D, model g on plane G, the height probe,
// and finally onto the bottleneck the camera measured. Sees only robot::Robot.
#include <optional>
#include <string>

#include "geometry/pose.hpp"
#include "nodes/pose_ports.hpp"
#include "nodes/vision.hpp"
#include "nodes/waypoint_motion.hpp"
#include "perception/coarse_model.hpp"
#include "perception/coarse_reach.hpp"
#include "robot/robot.hpp"

namespace c2f::nodes {

class LearnedCoarseLoop {
 public:
  enum class State { kMoving, kDone, kFailed };

  /// Loads `models_dir`/coarse_f.yml and `models_dir`/coarse_g.yml (the planner's pixel growth
  /// from g's metadata, as `c2f eval coarse` does); throws perception::ModelError naming the
  /// file when one is missing, corrupt or of another kind.
  explicit LearnedCoarseLoop(const std::string& models_dir);
  // The planner points at f_ and g_: the loop stays where it was made.
  LearnedCoarseLoop(const LearnedCoarseLoop&) = delete;
  LearnedCoarseLoop& operator=(const LearnedCoarseLoop&) = delete;

  /// Begins a new loop: first a straight move of the end effector to `look_from` (table frame).
  /// Every image is first searched for the object `expected` describes (select_object, the
  /// outlines read on the plane z = `top_guess_m`, as the geometric path does before it has
  /// measured the top): when none or several match, the loop fails with select_object's reason;
  /// when other objects are in view, they are painted over with the table's colour
  /// (keep_only_object) before the models see the image, so f and g drive toward the intended one.
  void start(const geometry::Pose4& look_from, const ObjectExpectation& expected, double top_guess_m);
  /// Call once per tick. Each image is taken with the arm at rest after the previous move.
  /// kDone: the arm is at the measured bottleneck and result() holds the object; kFailed: why in
  /// failure() (the arm is not stopped here; the caller fails the skill).
  State update(robot::Robot& robot);

  const std::string& failure() const { return failure_; }
  /// Precondition: update() returned kDone.
  const perception::CoarseResult& result() const { return *planner_->result(); }

 private:
  State failed(std::string reason);

  perception::CoarseModel f_, g_;
  ObjectExpectation expected_;
  double top_guess_m_ = 0.05;
  perception::CoarseReachParams params_;
  std::optional<perception::CoarseReachPlanner> planner_;
  WaypointMotion motion_;
  /// The current move is the last one, onto the measured bottleneck.
  bool finishing_ = false;
  /// The phase the current move belongs to (for a refusal's reason).
  perception::CoarsePhase moving_for_ = perception::CoarsePhase::kCoarse;
  std::string failure_;
};

/// The object's size as the learned loop measured it, in CoarseReach's output convention: the
/// bounding rectangle on the outline's plane, the top's height (a sphere's top is its diameter
/// above the table, its outline read at the centre), and the face count (0 = round).
ObjectSize learned_object_size(const perception::CoarseResult& result);

/// `image` with every pixel of `object_mask` (segment_objects) outside `keep`'s outline (grown by
/// `margin_px`) set to the mean colour of the pixels outside `object_mask` (the table): the other
/// objects vanish, `keep` and the table stay as they were. Pure.
cv::Mat keep_only_object(const cv::Mat& image, const cv::Mat& object_mask, const perception::Blob& keep,
                         int margin_px = 3);

}  // namespace c2f::nodes
