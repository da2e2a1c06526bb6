#include "app/trial_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "geometry/units.hpp"

namespace c2f::app {

std::vector<BoxInterior> box_interiors(const std::vector<sim::Wall>& walls) {
  struct Group {
    std::optional<double> theta;
    std::vector<const sim::Wall*> walls;
  };
  std::map<std::string, Group> groups;
  for (const sim::Wall& w : walls) {
    const auto cut = w.name.rfind('_');
    if (cut == std::string::npos) continue;
    std::string base = w.name.substr(0, cut);
    std::string side = w.name.substr(cut + 1);
    if (side == "a" || side == "b") {
      const auto cut2 = base.rfind('_');
      if (cut2 == std::string::npos) continue;
      side = base.substr(cut2 + 1);
      base = base.substr(0, cut2);
    }
    if (side != "px" && side != "nx" && side != "py" && side != "ny") continue;
    Group& g = groups[base];
    if ((side == "py" || side == "ny") && !g.theta) g.theta = w.pose.theta_rad;
    if ((side == "px" || side == "nx") && !g.theta) g.theta = w.pose.theta_rad - geometry::kPi / 2;
    g.walls.push_back(&w);
  }
  std::vector<BoxInterior> boxes;
  for (const auto& [name, g] : groups) {
    if (g.walls.size() < 3 || !g.theta) continue;
    const double c = std::cos(*g.theta), s = std::sin(*g.theta);
    // Bounds of the walls' inner faces in the box-aligned frame: each wall's extent shrunk by
    // its thickness toward the inside is found from the outer bounds minus the thickness.
    double lo_x = std::numeric_limits<double>::infinity(), hi_x = -lo_x, lo_y = lo_x, hi_y = -lo_x;
    double t = 0;
    for (const sim::Wall* w : g.walls) {
      t = w->thickness_m;
      const double wc = std::cos(w->pose.theta_rad), ws = std::sin(w->pose.theta_rad);
      for (int i = 0; i < 4; ++i) {
        const double ax = (i & 1 ? 0.5 : -0.5) * w->length_m, ay = (i & 2 ? 0.5 : -0.5) * w->thickness_m;
        const double px = w->pose.x_m + wc * ax - ws * ay, py = w->pose.y_m + ws * ax + wc * ay;
        const double bx = c * px + s * py, by = -s * px + c * py;
        lo_x = std::min(lo_x, bx), hi_x = std::max(hi_x, bx), lo_y = std::min(lo_y, by), hi_y = std::max(hi_y, by);
      }
    }
    BoxInterior b;
    b.name = name;
    const double mx = (lo_x + hi_x) / 2, my = (lo_y + hi_y) / 2;
    b.pose = {c * mx - s * my, s * mx + c * my, *g.theta};
    b.half_x_m = (hi_x - lo_x) / 2 - t;
    b.half_y_m = (hi_y - lo_y) / 2 - t;
    if (b.half_x_m > 0 && b.half_y_m > 0) boxes.push_back(b);
  }
  return boxes;
}

geometry::SymmetryPeriod metric_symmetry(const sim::ObjectSpec& spec) {
  if (spec.shape == sim::ShapeKind::kBox && std::abs(spec.size_x_m - spec.size_y_m) < 1e-9) return geometry::kPi / 2;
  return spec.symmetry();
}

bool footprint_inside(const sim::ObjectSpec& spec, const geometry::Pose2& pose, const BoxInterior& box) {
  const geometry::Pose2 X_BoxObject = geometry::compose(geometry::inverse(box.pose), pose);
  auto inside = [&](const Eigen::Vector2d& p, double margin) {
    return std::abs(p.x()) + margin <= box.half_x_m && std::abs(p.y()) + margin <= box.half_y_m;
  };
  if (!spec.is_prism()) return inside(X_BoxObject.position(), spec.radius_m);
  return std::all_of(spec.footprint_m.begin(), spec.footprint_m.end(),
                     [&](const Eigen::Vector2d& v) { return inside(geometry::transform(X_BoxObject, v), 0.0); });
}

ObjectMetrics object_metrics(const std::string& name, const sim::ObjectSpec& spec, const geometry::Pose2& final_pose,
                             const std::optional<geometry::Pose2>& target, const std::vector<BoxInterior>& boxes) {
  ObjectMetrics m;
  m.name = name;
  m.final_pose = final_pose;
  m.target = target;
  if (target) {
    m.err_x_m = final_pose.x_m - target->x_m;
    m.err_y_m = final_pose.y_m - target->y_m;
    m.err_theta_rad = geometry::symmetric_angle_error(final_pose.theta_rad, target->theta_rad, metric_symmetry(spec));
  }
  if (!boxes.empty()) {
    m.inside_box = std::any_of(boxes.begin(), boxes.end(),
                               [&](const BoxInterior& b) { return footprint_inside(spec, final_pose, b); });
  }
  return m;
}

}  // namespace c2f::app
