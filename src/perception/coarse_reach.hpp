#pragma once
// The closed loop of the coarse phase (paper §III.B, Fig. 2) as a step function: each call takes
// the image at the arm's current (still) pose and returns where to move next. Model f guides the
// camera down through region D; near plane G model g takes over and centres it on the
// bottleneck; then a height probe (a second view higher up) measures the height of the object's
// outline from the change of its apparent size (or, for a round outline both views explain as a
// sphere resting on the table, the sphere's radius: round_outline.hpp), and the object's pose
// and size are read from the bottleneck image through the camera model. No ground truth is used.
#include <optional>
#include <string>

#include "geometry/pose.hpp"
#include "perception/coarse_model.hpp"
#include "perception/localisation.hpp"
#include "robot/calibration.hpp"

namespace c2f::perception {

/// Geometry shared by data collection and the closed loop: plane G is `g_clearance_m` above the
/// object's top (end-effector height), region D spans from G up to `d_max_height_m` above the
/// table, `d_half_width_m` either side of the bottleneck.
struct CoarseRegion {
  double g_clearance_m = 0.09;
  double d_max_height_m = 0.30;
  double d_half_width_m = 0.07;
  /// Half-width of plane G's region (lateral offsets from the bottleneck).
  double g_half_width_m = 0.02;
};

struct CoarseReachParams {
  CoarseRegion region;
  /// Switch from f to g when f predicts the bottleneck within these.
  double switch_dz_m = 0.012;
  double switch_dxy_m = 0.02;
  /// Fraction of f's predicted move taken per step, and the longest step.
  double f_gain = 0.8;
  double max_step_m = 0.06;
  /// g has converged when its predicted move is below these.
  double converged_xy_m = 0.0015;
  double converged_theta_rad = 0.05;
  /// Fraction of g's predicted move taken per step (damps its noise near the bottleneck).
  double g_gain = 0.7;
  int max_f_steps = 20;
  int max_g_steps = 6;
  /// The height probe's second view, this much above the bottleneck.
  double probe_rise_m = 0.05;
  /// Added to the blob rectangle's sides (see locate_object); from the model file.
  double pixel_growth_px = 1.0;
  SegmentationParams segmentation;
};

enum class CoarsePhase { kCoarse, kFine, kProbe, kDone, kFailed };
const char* phase_name(CoarsePhase phase);

/// What to do next: move to `target` then call step() again, unless failed; when done, `target`
/// is the measured bottleneck (move there to finish).
struct CoarseStep {
  CoarsePhase phase = CoarsePhase::kCoarse;
  geometry::Pose4 target;
  BottleneckTransform prediction;
  std::string reason;  ///< why it failed, or how it converged
};

/// The coarse phase's result: the object as seen from the bottleneck.
struct CoarseResult {
  ObjectObservation object;
  /// Height of the object's outline above the table, metres: its top for a prism or cylinder,
  /// the centre for a sphere (the plane its position is read on).
  double outline_height_m = 0;
  /// The outline was recognised as a sphere resting on the table (sphere_on_table_radius_m):
  /// the object's size is the sphere's diameter, not the silhouette's back-projection.
  bool sphere = false;
  /// The bottleneck as the camera measured it (above the object's centre at the height where g
  /// converged, aligned with its rectangle): the final step's target.
  geometry::Pose4 bottleneck;
  int f_steps = 0;
  int g_steps = 0;
};

class CoarseReachPlanner {
 public:
  CoarseReachPlanner(const CoarseModel& f, const CoarseModel& g, CoarseReachParams params)
      : f_(&f), g_(&g), params_(params) {}

  /// One iteration with the image taken at `ee` (the arm at rest there).
  CoarseStep step(const cv::Mat& image, const robot::CameraCalibration& camera, const geometry::Pose4& ee);
  const std::optional<CoarseResult>& result() const { return result_; }
  CoarsePhase phase() const { return phase_; }

 private:
  CoarseStep fail(std::string reason);
  geometry::Pose4 apply(const geometry::Pose4& ee, const BottleneckTransform& t, double gain, bool keep_height) const;

  const CoarseModel* f_;
  const CoarseModel* g_;
  CoarseReachParams params_;
  CoarsePhase phase_ = CoarsePhase::kCoarse;
  int f_steps_ = 0, g_steps_ = 0;
  std::optional<Blob> bottleneck_blob_;
  geometry::Pose4 bottleneck_;
  std::optional<CoarseResult> result_;
};

/// The height of an outline seen at two camera heights (camera z in the table frame) with
/// apparent linear sizes s1, s2 (px): s1 (z1 - h) = s2 (z2 - h). nullopt when the sizes do not
/// shrink with height.
std::optional<double> outline_height_from_two_views(double z1_m, double s1_px, double z2_m, double s2_px);

}  // namespace c2f::perception
