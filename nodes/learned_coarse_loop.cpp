#include "nodes/learned_coarse_loop.hpp"

#include <opencv2/imgproc.hpp>

#include <fmt/format.h>
#include <filesystem>

namespace c2f::nodes {

namespace {
perception::CoarseModel load_model(const std::string& models_dir, const char* file, const char* kind) {
  return perception::CoarseModel::load((std::filesystem::path(models_dir) / file).string(), kind);
}

/// The arm's speed along each step (m/s), as `c2f eval coarse` moves it.
constexpr double kStepSpeed_m_s = 0.2;
}  // namespace

LearnedCoarseLoop::LearnedCoarseLoop(const std::string& models_dir)
    : f_(load_model(models_dir, "coarse_f.yml", perception::kCoarseModelKindF)),
      g_(load_model(models_dir, "coarse_g.yml", perception::kCoarseModelKindG)) {
  // The blob rectangle's growth was calibrated on g's training data; the model file carries it.
  const auto& meta = g_.regressor().metadata();
  if (const auto it = meta.find("pixel_growth_px"); it != meta.end()) params_.pixel_growth_px = it->second;
}

void LearnedCoarseLoop::start(const geometry::Pose4& look_from, const ObjectExpectation& expected, double top_guess_m) {
  expected_ = expected;
  top_guess_m_ = top_guess_m;
  planner_.emplace(f_, g_, params_);
  motion_ = WaypointMotion({look_from}, kStepSpeed_m_s);
  finishing_ = false;
  moving_for_ = perception::CoarsePhase::kCoarse;
  failure_.clear();
}

LearnedCoarseLoop::State LearnedCoarseLoop::failed(std::string reason) {
  failure_ = std::move(reason);
  return State::kFailed;
}

LearnedCoarseLoop::State LearnedCoarseLoop::update(robot::Robot& robot) {
  if (!failure_.empty()) return State::kFailed;
  const WaypointMotion::State s = motion_.update(robot);
  if (s == WaypointMotion::State::kRefused) {
    return failed(
        fmt::format("move refused during the {}: {}", perception::phase_name(moving_for_), motion_.refusal()));
  }
  if (s == WaypointMotion::State::kMoving) return State::kMoving;
  if (finishing_) return State::kDone;
  // The planner bounds its own iterations (max_f_steps, max_g_steps, one probe), so this loop ends.
  // The plane the outlines are read on: the outline's measured height once the planner has it.
  const cv::Mat image = robot.camera_image();
  cv::Mat object_mask;
  const std::vector<SeenObject> seen =
      observe_objects(image, robot.camera_calibration(), robot.end_effector_pose(), top_guess_m_, &object_mask);
  const ObjectSelection selected = select_object(seen, expected_);
  if (!selected.object) return failed(selected.why);
  const cv::Mat view = seen.size() > 1 ? keep_only_object(image, object_mask, selected.object->blob) : image;
  const perception::CoarseStep step = planner_->step(view, robot.camera_calibration(), robot.end_effector_pose());
  if (step.phase == perception::CoarsePhase::kFailed) return failed(step.reason);
  finishing_ = step.phase == perception::CoarsePhase::kDone;
  moving_for_ = finishing_ ? perception::CoarsePhase::kDone : step.phase;
  motion_ = WaypointMotion({step.target}, kStepSpeed_m_s);
  // Start the move now so a refusal is reported at this tick, as the geometric path does.
  if (motion_.update(robot) == WaypointMotion::State::kRefused) {
    return failed(
        fmt::format("move refused during the {}: {}", perception::phase_name(moving_for_), motion_.refusal()));
  }
  return State::kMoving;
}

ObjectSize learned_object_size(const perception::CoarseResult& result) {
  const perception::ObjectObservation& o = result.object;
  const double top_m = result.sphere ? 2 * result.outline_height_m : result.outline_height_m;
  return {o.length_m, o.width_m, top_m, result.sphere ? 0 : o.faces};
}

cv::Mat keep_only_object(const cv::Mat& image, const cv::Mat& object_mask, const perception::Blob& keep,
                         int margin_px) {
  cv::Mat keep_mask = cv::Mat::zeros(object_mask.size(), CV_8UC1);
  cv::drawContours(keep_mask, std::vector<std::vector<cv::Point>>{keep.contour}, 0, cv::Scalar(255), cv::FILLED);
  if (margin_px > 0) {
    cv::dilate(keep_mask, keep_mask,
               cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * margin_px + 1, 2 * margin_px + 1)));
  }
  cv::Mat table_mask;
  cv::bitwise_not(object_mask, table_mask);
  const cv::Scalar table_colour = cv::mean(image, table_mask);
  cv::Mat others;
  cv::bitwise_and(object_mask, ~keep_mask, others);
  cv::Mat out = image.clone();
  out.setTo(table_colour, others);
  return out;
}

}  // namespace c2f::nodes
