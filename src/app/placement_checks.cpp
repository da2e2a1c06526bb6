#include "app/placement_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "control/push_face.hpp"
#include "geometry/units.hpp"
#include "nodes/push_planning.hpp"

namespace c2f::app {

using geometry::m_to_mm;

namespace {

/// The outline of `spec` at `pose` (table frame, m); round objects as a 24-gon.
std::vector<cv::Point2f> outline_at(const sim::ObjectSpec& spec, const geometry::Pose2& pose) {
  std::vector<Eigen::Vector2d> body = spec.footprint_m;
  if (body.empty()) {
    for (int i = 0; i < 24; ++i) {
      const double a = 2 * geometry::kPi * i / 24;
      body.emplace_back(spec.radius_m * std::cos(a), spec.radius_m * std::sin(a));
    }
  }
  std::vector<cv::Point2f> points;
  for (const Eigen::Vector2d& v : body) {
    const Eigen::Vector2d p = geometry::transform(pose, v);
    points.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  }
  return points;
}

std::vector<cv::Point2f> wall_outline(const sim::Wall& w) {
  std::vector<cv::Point2f> points;
  const double c = std::cos(w.pose.theta_rad), s = std::sin(w.pose.theta_rad);
  constexpr double kCorners[4][2] = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
  for (const auto& corner : kCorners) {
    const double x = corner[0] * w.length_m, y = corner[1] * w.thickness_m;
    points.emplace_back(static_cast<float>(w.pose.x_m + c * x - s * y), static_cast<float>(w.pose.y_m + s * x + c * y));
  }
  return points;
}

/// Area (m²) the two convex outlines share.
double overlap_m2(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b) {
  std::vector<cv::Point2f> common;
  return std::max(0.0, static_cast<double>(cv::intersectConvexConvex(a, b, common, true)));
}

std::string mm(double v_m) { return fmt::format("{:.0f}", m_to_mm(v_m) + 0.0); }
std::string point_mm(const Eigen::Vector2d& p) { return fmt::format("({}, {}) mm", mm(p.x()), mm(p.y())); }

const sim::ObjectSpec& spec_of(const sim::Scene& scene, const sim::SceneObject& o) {
  return *scene.catalogue.find(o.type);
}

/// The horizontal reach problem of the flange at `p`, or empty.
std::string reach_problem(const Eigen::Vector2d& p, const sim::Workspace& arm) {
  const double r = p.norm();
  if (r < arm.radius_min_m) {
    return fmt::format("{} mm from the base, inside the arm's {} mm inner reach", mm(r), mm(arm.radius_min_m));
  }
  if (r > arm.radius_max_m) {
    return fmt::format("{} mm from the base, beyond the arm's {} mm outer reach", mm(r), mm(arm.radius_max_m));
  }
  return {};
}

/// How far `p` must move away from (> 0) or toward (< 0) the base to lie inside the reach.
double reach_shortfall_m(const Eigen::Vector2d& p, const sim::Workspace& arm) {
  const double r = p.norm();
  return r < arm.radius_min_m ? arm.radius_min_m - r : r > arm.radius_max_m ? arm.radius_max_m - r : 0.0;
}

control::PushPlanParams plan_params(const sim::Scene& scene, double object_height_m) {
  control::PushPlanParams params;
  params.sensor_height_m = scene.arm.push_height_m;
  params.safe_height_m = std::max(0.15, object_height_m + 0.1);
  params.dome_radius_m = scene.tactile.dome_radius_m;
  params.p_FlangeSensor_m = scene.tactile.p_FlangeDomeCentre_m;
  return params;
}

}  // namespace

geometry::Pose2 nominal_pose(const sim::SceneObject& o) {
  return {(o.x_m.lo + o.x_m.hi) / 2, (o.y_m.lo + o.y_m.hi) / 2, (o.theta_rad.lo + o.theta_rad.hi) / 2};
}

control::Footprint footprint_of(const sim::ObjectSpec& spec, double* theta_offset_rad) {
  if (theta_offset_rad) *theta_offset_rad = 0;
  if (!spec.is_prism()) return {2 * spec.radius_m, 2 * spec.radius_m, 0};
  double x_lo = 1e9, x_hi = -1e9, y_lo = 1e9, y_hi = -1e9;
  for (const Eigen::Vector2d& v : spec.footprint_m) {
    x_lo = std::min(x_lo, v.x()), x_hi = std::max(x_hi, v.x()), y_lo = std::min(y_lo, v.y()),
    y_hi = std::max(y_hi, v.y());
  }
  const double ex = x_hi - x_lo, ey = y_hi - y_lo;
  const int faces = spec.shape == sim::ShapeKind::kBox ? 4 : static_cast<int>(spec.footprint_m.size());
  if (faces == 4 && ey > ex && theta_offset_rad) *theta_offset_rad = geometry::kPi / 2;
  return {std::max(ex, ey), std::min(ex, ey), faces};
}

std::optional<std::size_t> object_near(const sim::Scene& scene, const Eigen::Vector2d& p, double radius_m) {
  std::optional<std::size_t> best;
  double best_d = radius_m;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const double d = (nominal_pose(scene.objects[i]).position() - p).norm();
    if (d <= best_d) best_d = d, best = i;
  }
  return best;
}

std::vector<PlacementProblem> check_objects(const sim::Scene& scene, const sim::Workspace& arm) {
  std::vector<PlacementProblem> problems;
  const sim::TableSpec& t = scene.table;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const sim::SceneObject& o = scene.objects[i];
    const sim::ObjectSpec& spec = spec_of(scene, o);
    // The footprint over the corners of the range, at the range's ends and middle of theta.
    double x_lo = 1e9, x_hi = -1e9, y_lo = 1e9, y_hi = -1e9;
    for (double x : {o.x_m.lo, o.x_m.hi})
      for (double y : {o.y_m.lo, o.y_m.hi})
        for (double th : {o.theta_rad.lo, (o.theta_rad.lo + o.theta_rad.hi) / 2, o.theta_rad.hi})
          for (const cv::Point2f& p : outline_at(spec, {x, y, th})) {
            x_lo = std::min<double>(x_lo, p.x), x_hi = std::max<double>(x_hi, p.x);
            y_lo = std::min<double>(y_lo, p.y), y_hi = std::max<double>(y_hi, p.y);
          }
    const std::string table = fmt::format("the table is x {}..{} mm, y {}..{} mm", mm(t.x_min_m), mm(t.x_max_m),
                                          mm(t.y_min_m), mm(t.y_max_m));
    if (y_lo < t.y_min_m || y_hi > t.y_max_m) {
      problems.push_back({i, "y_mm",
                          fmt::format("lies off the table: it reaches y {}..{} mm and {}", mm(y_lo), mm(y_hi), table),
                          fmt::format("put its centre within y {}..{} mm", mm(t.y_min_m + (o.y_m.lo - y_lo)),
                                      mm(t.y_max_m - (y_hi - o.y_m.hi)))});
    }
    if (x_lo < t.x_min_m || x_hi > t.x_max_m) {
      problems.push_back({i, "x_mm",
                          fmt::format("lies off the table: it reaches x {}..{} mm and {}", mm(x_lo), mm(x_hi), table),
                          fmt::format("put its centre within x {}..{} mm", mm(t.x_min_m + (o.x_m.lo - x_lo)),
                                      mm(t.x_max_m - (x_hi - o.x_m.hi)))});
    }
    bool out_of_reach = false;
    for (double x : {o.x_m.lo, o.x_m.hi}) {
      for (double y : {o.y_m.lo, o.y_m.hi}) {
        const std::string why = reach_problem({x, y}, arm);
        if (why.empty() || out_of_reach) continue;
        out_of_reach = true;  // one message per object
        problems.push_back({i, "x_mm",
                            fmt::format("may have its centre at {}: {}, where the camera cannot look from above it",
                                        point_mm({x, y}), why),
                            fmt::format("move it {} mm {} the base", mm(std::abs(reach_shortfall_m({x, y}, arm))),
                                        reach_shortfall_m({x, y}, arm) > 0 ? "away from" : "toward")});
      }
    }
    const auto outline = outline_at(spec, nominal_pose(o));
    for (std::size_t j = i + 1; j < scene.objects.size(); ++j) {
      const sim::SceneObject& other = scene.objects[j];
      if (overlap_m2(outline, outline_at(spec_of(scene, other), nominal_pose(other))) > 0) {
        problems.push_back({i, "", fmt::format("overlaps object '{}' ({})", other.name, other.defined_at),
                            "move them apart so their outlines do not touch"});
      }
    }
    for (const sim::Wall& w : scene.walls) {
      if (overlap_m2(outline, wall_outline(w)) > 0) {
        problems.push_back({i, "", fmt::format("overlaps the wall '{}'", w.name), "move it clear of the wall"});
      }
    }
  }
  return problems;
}

std::vector<PlacementProblem> check_target(const sim::Scene& scene, const geometry::Pose2& target,
                                           std::optional<std::size_t> object, const sim::Workspace& arm) {
  std::vector<PlacementProblem> problems;
  const Eigen::Vector2d p = target.position();
  const sim::TableSpec& t = scene.table;
  if (p.x() < t.x_min_m || p.x() > t.x_max_m || p.y() < t.y_min_m || p.y() > t.y_max_m) {
    problems.push_back({object, "",
                        fmt::format("target {} is off the table (x {}..{} mm, y {}..{} mm)", point_mm(p), mm(t.x_min_m),
                                    mm(t.x_max_m), mm(t.y_min_m), mm(t.y_max_m)),
                        "choose a target on the table"});
    return problems;
  }
  if (p.norm() < arm.radius_min_m) {
    problems.push_back({object, "", fmt::format("target {} is {}", point_mm(p), reach_problem(p, arm)),
                        fmt::format("move the target at least {} mm farther from the base (x, y) = (0, 0)",
                                    mm(arm.radius_min_m - p.norm()))});
    return problems;
  }
  if (!object) return problems;
  const sim::ObjectSpec& spec = spec_of(scene, scene.objects[*object]);
  double offset = 0;
  const control::Footprint fp = footprint_of(spec, &offset);
  const geometry::Pose2 start = nominal_pose(scene.objects[*object]);
  const geometry::Pose2 at_start{start.x_m, start.y_m, start.theta_rad + offset};
  const geometry::Pose2 at_target{target.x_m, target.y_m, target.theta_rad + offset};
  const control::PushPlanParams params = plan_params(scene, spec.height_m);
  nodes::SkillWorkspace ws;
  ws.radius_min_m = arm.radius_min_m;
  ws.radius_max_m = arm.radius_max_m;
  const std::vector<double> directions = control::push_directions_toward(at_start, fp, p);
  if (directions.empty()) return problems;
  const std::pair<geometry::Pose2, const char*> cases[] = {{at_start, "at its start"}, {at_target, "on the target"}};
  for (const auto& [pose, when] : cases) {
    const nodes::ReachablePlan plan = nodes::first_reachable_plan(scene.arm.home, pose, fp, directions, params, ws);
    if (ws.reaches(plan.plan.contact_pose)) continue;
    const Eigen::Vector2d flange{plan.plan.contact_pose.x_m, plan.plan.contact_pose.y_m};
    const double shortfall = reach_shortfall_m(flange, arm);
    problems.push_back(
        {object, "",
         fmt::format("the push toward target {} needs the flange at {} with the object {}: {}", point_mm(p),
                     point_mm(flange), when, reach_problem(flange, arm)),
         fmt::format("move the {} about {} mm {} the base", std::string(when) == "on the target" ? "target" : "object",
                     mm(std::abs(shortfall)), shortfall > 0 ? "away from" : "toward")});
  }
  return problems;
}

}  // namespace c2f::app
