#include "nodes/coarse_reach.hpp"

#include <fmt/format.h>
#include <cmath>
#include <limits>

#include "geometry/angles.hpp"
#include "geometry/units.hpp"
#include "nodes/vision.hpp"
#include "perception/model_error.hpp"
#include "perception/round_outline.hpp"

namespace c2f::nodes {

using geometry::mm_to_m;

namespace {
constexpr const char* kCutReason = "the object is cut by the camera image border";

/// The diameter (px) of the disc whose area is `sqrt_area_px`² (a round outline's size as the
/// views store it, sqrt(area)): area = pi d² / 4.
double round_outline_diameter_px(double sqrt_area_px) { return 2 * sqrt_area_px / std::sqrt(geometry::kPi); }

/// "x;y;z" of `p` in whole mm, for failure reasons (no "-0").
std::string position_mm(const geometry::Pose4& p) {
  const auto mm = [](double v_m) {
    const double r = std::round(geometry::m_to_mm(v_m));
    return r == 0 ? 0.0 : r;
  };
  return fmt::format("{:.0f};{:.0f};{:.0f}", mm(p.x_m), mm(p.y_m), mm(p.z_m));
}
}  // namespace

bt::PortsList CoarseReach::provided_ports() {
  return {bt::input_port<geometry::Pose4>(
              "look_from", "{look_from}",
              "Where the camera first looks from \"x;y;z;r\" (mm, deg); unset: from where the arm is"),
          bt::input_port<std::string>("vision", "geometric", "Localisation: geometric | learned"),
          bt::input_port<std::string>("near", "",
                                      "Where the object should be, \"x;y\" (mm); empty: the only object in view"),
          bt::input_port<double>("near_radius_mm", 60.0, "How far from near its centre may be (mm)"),
          bt::input_port<std::string>("expected_size_mm", "", "Expected rectangle \"length;width\" (mm); empty: any"),
          bt::input_port<int>("expected_faces", -1, "Expected flat faces (0 round, 3..); -1: any"),
          bt::input_port<double>("size_tolerance_mm", 10.0, "Tolerance on expected_size_mm (mm)"),
          bt::input_port<double>("bottleneck_height_mm", 170.0, "End-effector height at the bottleneck (mm)"),
          bt::input_port<double>("converge_mm", 1.0, "Stop when the estimate moves less than this (mm)"),
          bt::input_port<double>("top_guess_mm", 50.0, "Object top height assumed before it is measured (mm)"),
          bt::output_port<geometry::Pose2>("object_pose", "{object_pose}", "Object pose from vision (mm, mm, deg)"),
          bt::output_port<ObjectSize>("object_size", "{object_size}", "Object size from vision (mm)")};
}

bt::NodeStatus CoarseReach::move_above(const Eigen::Vector2d& p, double z_m, Phase next) {
  motion_ =
      WaypointMotion({flange_above(robot().camera_calibration(), p, z_m, robot().end_effector_pose().r_rad)}, 0.2);
  phase_ = next;
  if (motion_.update(robot()) == WaypointMotion::State::kRefused) return fail("move refused: " + motion_.refusal());
  return bt::NodeStatus::kRunning;
}

bt::NodeStatus CoarseReach::look_again_above(const Eigen::Vector2d& p_Table, const std::string& why) {
  const geometry::Pose4 ee = robot().end_effector_pose();
  if (border_moves_ >= kMaxBorderMoves) {
    return fail(fmt::format("{} after {} moves of the camera above the part in view (the last view from {} mm)", why,
                            border_moves_, position_mm(ee)));
  }
  ++border_moves_;
  const geometry::Pose4 target = flange_above(robot().camera_calibration(), p_Table, ee.z_m, ee.r_rad);
  motion_ = WaypointMotion({target}, 0.2);
  if (motion_.update(robot()) == WaypointMotion::State::kRefused) {
    return fail(fmt::format("{}; move {} of {} to see it whole (end effector to {} mm) refused: {}", why, border_moves_,
                            kMaxBorderMoves, position_mm(target), motion_.refusal()));
  }
  return bt::NodeStatus::kRunning;
}

bt::NodeStatus CoarseReach::start() {
  const std::string vision = get_input<std::string>("vision");
  learned_.reset();
  if (vision != "geometric" && vision != "learned") {
    return fail(fmt::format("vision = '{}': must be 'geometric' or 'learned'", vision));
  }
  const geometry::Pose4 look = try_get_input<geometry::Pose4>("look_from").value_or(robot().end_effector_pose());
  if (vision == "learned") {
    try {
      learned_ = std::make_unique<LearnedCoarseLoop>(context().models_dir);
    } catch (const perception::ModelError& e) {
      return fail(fmt::format("vision = 'learned': {}", e.what()));
    }
  }
  // Without `near` the object is expected anywhere in view (one object).
  expected_ = expectation_from_ports(get_input<std::string>("near"), get_input<double>("near_radius_mm"),
                                     get_input<std::string>("expected_size_mm"), get_input<int>("expected_faces"),
                                     get_input<double>("size_tolerance_mm"), {look.x_m, look.y_m},
                                     std::numeric_limits<double>::infinity());
  if (learned_) {
    learned_->start(look, expected_, mm_to_m(get_input<double>("top_guess_mm")));
    return running_learned();
  }
  look_z_m_ = look.z_m;
  bottleneck_z_m_ = mm_to_m(get_input<double>("bottleneck_height_mm"));
  converge_m_ = mm_to_m(get_input<double>("converge_mm"));
  outline_height_m_ = mm_to_m(get_input<double>("top_guess_mm"));
  sphere_radius_m_.reset();
  if (!(bottleneck_z_m_ < look_z_m_)) return fail("bottleneck_height_mm must be below look_from's z");
  views_.clear();
  last_.reset();
  iterations_ = 0;
  border_moves_ = 0;
  motion_ = WaypointMotion({look}, 0.2);
  phase_ = Phase::kToLookFrom;
  return running();
}

bt::NodeStatus CoarseReach::running_learned() {
  switch (learned_->update(robot())) {
    case LearnedCoarseLoop::State::kMoving: return bt::NodeStatus::kRunning;
    case LearnedCoarseLoop::State::kFailed: return fail(learned_->failure());
    case LearnedCoarseLoop::State::kDone: break;
  }
  const perception::CoarseResult& r = learned_->result();
  const ObjectSize size = learned_object_size(r);
  set_output("object_pose", r.object.pose);
  set_output("object_size", size);
  emit_localisation("coarse", r.object.pose, size.length_m, size.width_m);
  return succeed(fmt::format("object at {} size {} (learned: {} f and {} g steps)",
                             bt::StringConverter<geometry::Pose2>::to_string(r.object.pose),
                             bt::StringConverter<ObjectSize>::to_string(size), r.f_steps, r.g_steps));
}

bt::NodeStatus CoarseReach::running() {
  if (learned_) return running_learned();
  const WaypointMotion::State s = motion_.update(robot());
  if (s == WaypointMotion::State::kRefused) return fail("move refused: " + motion_.refusal());
  if (s == WaypointMotion::State::kMoving) return bt::NodeStatus::kRunning;
  const ObjectSelection seen = select_object(observe_objects(robot(), outline_height_m_), expected_);
  if (!seen.object) return fail(seen.why);
  if (seen.object->cut_by_border()) return look_again_above(seen.object->centre_Table, kCutReason);
  const std::optional<perception::ObjectObservation> obs = seen.object->observation;
  const double size_px = seen.object->apparent_size_px;
  const double z_cam = camera_height_m(robot().camera_calibration(), robot().end_effector_pose());
  switch (phase_) {
    case Phase::kToLookFrom: return move_above(obs->pose.position(), look_z_m_, Phase::kAboveHigh);
    case Phase::kAboveHigh:
      views_.push_back({z_cam, size_px});
      return move_above(obs->pose.position(), bottleneck_z_m_, Phase::kAboveLow);
    case Phase::kAboveLow: {
      views_.push_back({z_cam, size_px});
      // A round outline may be a sphere's silhouette, which the disc model below reads several
      // percent small and too high; a sphere resting on the table explains both views with one
      // radius, and its outline is then read on the plane through its centre.
      if (obs->faces == 0) sphere_radius_m_ = sphere_radius_m(robot().camera_calibration().intrinsics.fx_px);
      if (sphere_radius_m_) {
        outline_height_m_ = *sphere_radius_m_;
      } else if (auto h = perception::estimate_top_height_m(views_)) {
        outline_height_m_ = *h;
      }
      // Re-read this view with the measured outline height.
      const ObjectSelection again = select_object(observe_objects(robot(), outline_height_m_), expected_);
      if (!again.object || again.object->cut_by_border()) {
        // This view's first reading was whole, so the cut is noise at the border: drop the view
        // and look again from above the part in view.
        views_.pop_back();
        sphere_radius_m_.reset();
        return again.object ? look_again_above(again.object->centre_Table, kCutReason) : fail(again.why);
      }
      last_ = again.object->observation;
      return move_above(last_->pose.position(), bottleneck_z_m_, Phase::kRefine);
    }
    case Phase::kRefine: {
      const double moved = (obs->pose.position() - last_->pose.position()).norm();
      last_ = obs;
      if (moved > converge_m_ && ++iterations_ < 6) {
        return move_above(obs->pose.position(), bottleneck_z_m_, Phase::kRefine);
      }
      const ObjectSize size = sphere_radius_m_
                                  ? ObjectSize{2 * *sphere_radius_m_, 2 * *sphere_radius_m_, 2 * *sphere_radius_m_, 0}
                                  : ObjectSize{obs->length_m, obs->width_m, outline_height_m_, obs->faces};
      set_output("object_pose", obs->pose);
      set_output("object_size", size);
      emit_localisation("coarse", obs->pose, size.length_m, size.width_m);
      return succeed(
          fmt::format("object at {} size {}{}", bt::StringConverter<geometry::Pose2>::to_string(obs->pose),
                      bt::StringConverter<ObjectSize>::to_string(size),
                      border_moves_ == 0
                          ? ""
                          : fmt::format(" (after {} move(s) toward it: cut by the image border)", border_moves_)));
    }
  }
  return fail("unreachable phase");
}

std::optional<double> CoarseReach::sphere_radius_m(double focal_px) const {
  std::vector<perception::ApparentSize> diameters;
  for (const perception::ApparentSize& v : views_) {
    diameters.push_back({v.camera_height_m, round_outline_diameter_px(v.size_px)});
  }
  return perception::sphere_on_table_radius_m(diameters, focal_px);
}

}  // namespace c2f::nodes
