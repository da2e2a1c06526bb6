#include "app/skill_event_rows.hpp"

#include "geometry/units.hpp"

namespace c2f::app {

using geometry::m_to_mm;
using geometry::rad_to_deg;

std::optional<db::SkillEvent> SkillEventRows::row(const nodes::SkillEventRecord& e) {
  if (e.kind == "start") {
    start_time_s_[e.node_path] = e.time_s;
    return std::nullopt;
  }
  db::SkillEvent row;
  row.path = e.node_path;
  row.skill = e.skill;
  if (e.skill == "PushStage1") row.stage = 1;
  if (e.skill == "PushStage2") row.stage = 2;
  if (e.skill == "PushStage3") row.stage = 3;
  const auto start = start_time_s_.find(e.node_path);
  row.start_time_s = start != start_time_s_.end() ? start->second : e.time_s;
  if (start != start_time_s_.end()) start_time_s_.erase(start);
  row.end_time_s = e.time_s;
  row.result = e.kind;
  row.details = e.details;
  return row;
}

std::vector<db::SkillEvent> SkillEventRows::close_open() {
  std::vector<db::SkillEvent> rows;
  for (const auto& [path, start_s] : start_time_s_) {
    db::SkillEvent row;
    row.path = path;
    row.skill = path.substr(path.rfind('/') + 1);
    row.start_time_s = start_s;
    row.result = "running";
    rows.push_back(std::move(row));
  }
  start_time_s_.clear();
  return rows;
}

db::Localisation localisation_row(const nodes::LocalisationRecord& l) {
  db::Localisation row;
  row.time_s = l.time_s;
  row.kind = l.kind == "check" ? "relocalise" : l.kind;
  row.estimate_x_mm = m_to_mm(l.estimate.x_m);
  row.estimate_y_mm = m_to_mm(l.estimate.y_m);
  return row;
}

db::Sample sample_row(const nodes::PushSampleRecord& s, const db::PlanarPoseMm& object_mm) {
  db::Sample row;
  row.time_s = s.time_s;
  row.ee_x_mm = m_to_mm(s.end_effector.x_m);
  row.ee_y_mm = m_to_mm(s.end_effector.y_m);
  row.ee_z_mm = m_to_mm(s.end_effector.z_m);
  row.ee_r_deg = rad_to_deg(s.end_effector.r_rad);
  row.object = object_mm;
  row.stage = s.stage;
  if (s.in_contact) {
    row.contact_depth_mm = m_to_mm(s.contact_depth_m);
    row.contact_angle_deg = rad_to_deg(s.contact_angle_rad);
  }
  return row;
}

}  // namespace c2f::app
