#include "perception/coarse_reach.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "geometry/angles.hpp"
#include "geometry/units.hpp"
#include "perception/outline_polygon.hpp"
#include "perception/round_outline.hpp"

namespace c2f::perception {

const char* phase_name(CoarsePhase phase) {
  switch (phase) {
    case CoarsePhase::kCoarse: return "coarse (model f)";
    case CoarsePhase::kFine: return "fine (model g)";
    case CoarsePhase::kProbe: return "height probe";
    case CoarsePhase::kDone: return "done";
    case CoarsePhase::kFailed: return "failed";
  }
  return "?";
}

std::optional<double> outline_height_from_two_views(double z1_m, double s1_px, double z2_m, double s2_px) {
  if (!(s1_px > s2_px) || !(z2_m > z1_m) || !(s2_px > 0)) return std::nullopt;
  return (s1_px * z1_m - s2_px * z2_m) / (s1_px - s2_px);
}

namespace {
double linear_size_px(const Blob& blob, double growth_px) {
  return std::sqrt((blob.rect.size.width + growth_px) * (blob.rect.size.height + growth_px));
}
}  // namespace

CoarseStep CoarseReachPlanner::fail(std::string reason) {
  phase_ = CoarsePhase::kFailed;
  CoarseStep s;
  s.phase = phase_;
  s.reason = std::move(reason);
  return s;
}

geometry::Pose4 CoarseReachPlanner::apply(const geometry::Pose4& ee, const BottleneckTransform& t, double gain,
                                          bool keep_height) const {
  double dx = gain * t.dx_m, dy = gain * t.dy_m, dz = keep_height ? 0.0 : gain * t.dz_m;
  const double length = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (length > params_.max_step_m) {
    const double k = params_.max_step_m / length;
    dx *= k, dy *= k, dz *= k;
  }
  const double c = std::cos(ee.r_rad), s = std::sin(ee.r_rad);
  return {ee.x_m + c * dx - s * dy, ee.y_m + s * dx + c * dy, ee.z_m + dz,
          geometry::wrap_angle(ee.r_rad + gain * t.dtheta_rad)};
}

CoarseStep CoarseReachPlanner::step(const cv::Mat& image, const robot::CameraCalibration& camera,
                                    const geometry::Pose4& ee) {
  if (phase_ == CoarsePhase::kDone || phase_ == CoarsePhase::kFailed) {
    CoarseStep s;
    s.phase = phase_;
    s.target = ee;
    return s;
  }
  const Eigen::Isometry3d X_TC = camera_pose(camera, ee);
  const double camera_height_m = X_TC.translation().z();
  const cv::Mat mask = segment_objects(image, params_.segmentation);
  const std::optional<Blob> blob = select_blob(mask, params_.segmentation);
  if (!blob) return fail(fmt::format("no object in view during the {}", phase_name(phase_)));

  if (phase_ == CoarsePhase::kProbe) {
    const double z1 = camera_pose(camera, bottleneck_).translation().z();
    const double s1 = linear_size_px(*bottleneck_blob_, params_.pixel_growth_px);
    const double s2 = linear_size_px(*blob, params_.pixel_growth_px);
    const auto h = outline_height_from_two_views(z1, s1, camera_height_m, s2);
    if (!h || *h < -0.01 || *h > z1 - 0.01) {
      return fail(
          fmt::format("height probe: the object's apparent size did not shrink with distance "
                      "({:.1f} px at {:.0f} mm, {:.1f} px at {:.0f} mm{})",
                      s1, geometry::m_to_mm(z1), s2, geometry::m_to_mm(camera_height_m),
                      bottleneck_blob_->touches_border ? "; cut off by the image border" : ""));
    }
    CoarseResult r;
    // A round outline may be a sphere's silhouette, which the disc model reads several percent
    // small; a sphere resting on the table explains both views with one radius.
    const std::optional<double> sphere_r =
        count_faces(bottleneck_blob_->contour) == 0
            ? sphere_on_table_radius_m({{z1, s1}, {camera_height_m, s2}}, camera.intrinsics.fx_px)
            : std::nullopt;
    r.outline_height_m = sphere_r ? *sphere_r : std::max(0.0, *h);
    r.object = locate_object(*bottleneck_blob_, camera, bottleneck_, r.outline_height_m, params_.pixel_growth_px);
    if (sphere_r) {
      r.object.length_m = r.object.width_m = 2 * *sphere_r;
      r.sphere = true;
    }
    // The bottleneck as measured: above the centre, at plane G, aligned with the rectangle.
    r.bottleneck = {r.object.pose.x_m, r.object.pose.y_m, bottleneck_.z_m,
                    bottleneck_.r_rad +
                        geometry::wrap_to_period(r.object.pose.theta_rad - bottleneck_.r_rad, geometry::kPi / 2)};
    r.f_steps = f_steps_;
    r.g_steps = g_steps_;
    result_ = r;
    phase_ = CoarsePhase::kDone;
    CoarseStep s;
    s.phase = phase_;
    s.target = r.bottleneck;
    s.reason = fmt::format("converged after {} f and {} g steps", f_steps_, g_steps_);
    return s;
  }

  const std::optional<cv::Mat> features =
      coarse_features(image, camera.intrinsics, camera_height_m, params_.segmentation);
  if (!features) return fail("no object in view");

  CoarseStep s;
  if (phase_ == CoarsePhase::kCoarse) {
    s.prediction = f_->predict(*features);
    const double dxy = std::hypot(s.prediction.dx_m, s.prediction.dy_m);
    if (std::abs(s.prediction.dz_m) > params_.switch_dz_m || dxy > params_.switch_dxy_m) {
      if (++f_steps_ > params_.max_f_steps) {
        return fail(fmt::format("model f did not reach plane G in {} steps", params_.max_f_steps));
      }
      s.phase = phase_;
      s.target = apply(ee, s.prediction, params_.f_gain, false);
      return s;
    }
    phase_ = CoarsePhase::kFine;
  }
  // Plane G: model g.
  s.prediction = g_->predict(*features);
  const bool converged = std::hypot(s.prediction.dx_m, s.prediction.dy_m) < params_.converged_xy_m &&
                         std::abs(s.prediction.dtheta_rad) < params_.converged_theta_rad;
  if (converged || g_steps_ >= params_.max_g_steps) {
    bottleneck_ = ee;
    bottleneck_blob_ = *blob;
    phase_ = CoarsePhase::kProbe;
    s.phase = phase_;
    s.target = {ee.x_m, ee.y_m, ee.z_m + params_.probe_rise_m, ee.r_rad};
    s.reason = converged ? "g converged" : "g step limit reached";
    return s;
  }
  ++g_steps_;
  s.phase = phase_;
  s.target = apply(ee, s.prediction, params_.g_gain, false);
  return s;
}

}  // namespace c2f::perception
