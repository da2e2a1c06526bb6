#include "app/sim_session.hpp"

#include "app/run_setup.hpp"
#include "app/skill_event_rows.hpp"
#include "geometry/units.hpp"

namespace c2f::app {

using geometry::m_to_mm;
using geometry::rad_to_deg;

nodes::SkillWorkspace sim_workspace(const sim::Scene& scene, const sim::SimRobot& robot) {
  nodes::SkillWorkspace w;
  w.x_min_m = scene.table.x_min_m;
  w.x_max_m = scene.table.x_max_m;
  w.y_min_m = scene.table.y_min_m;
  w.y_max_m = scene.table.y_max_m;
  w.radius_min_m = robot.arm().workspace().radius_min_m;
  w.radius_max_m = robot.arm().workspace().radius_max_m;
  return w;
}

std::vector<std::pair<double, double>> outline_mm(const sim::ObjectSpec& spec) {
  std::vector<std::pair<double, double>> out;
  for (const auto& v : spec.footprint_m) out.emplace_back(m_to_mm(v.x()), m_to_mm(v.y()));
  return out;
}

db::Localisation localisation_with_truth(const nodes::LocalisationRecord& l, const sim::SimRobot& robot,
                                         std::size_t object) {
  db::Localisation row = localisation_row(l);
  const geometry::Pose2 truth = robot.world().object_pose(object);
  const auto period = metric_symmetry(robot.world().object_spec(object));
  if (period) row.estimate_theta_deg = rad_to_deg(l.estimate.theta_rad);
  row.truth = pose_mm(truth);
  if (auto e = geometry::symmetric_angle_error(l.estimate.theta_rad, truth.theta_rad, period)) {
    row.error_theta_deg = rad_to_deg(*e);
  }
  return row;
}

void set_pose_errors(db::TrialResult& r, const ObjectMetrics& m) {
  r.final_pose = pose_mm(m.final_pose);
  if (m.err_x_m) r.error_x_mm = m_to_mm(*m.err_x_m);
  if (m.err_y_m) r.error_y_mm = m_to_mm(*m.err_y_m);
  if (m.err_theta_rad) r.error_theta_deg = rad_to_deg(*m.err_theta_rad);
}

}  // namespace c2f::app
