#include "app/sim_report.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "app/blackboard_target.hpp"
#include "geometry/angles.hpp"
#include "geometry/units.hpp"

namespace c2f::app {
namespace {

using geometry::m_to_mm;
using geometry::rad_to_deg;

nlohmann::ordered_json opt_json(const std::optional<double>& v, double scale) {
  return v ? nlohmann::ordered_json(*v * scale) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json object_json(const ObjectMetrics& m, const std::optional<std::string>& moved_by) {
  nlohmann::ordered_json j;
  j["name"] = m.name;
  j["x_mm"] = m_to_mm(m.final_pose.x_m);
  j["y_mm"] = m_to_mm(m.final_pose.y_m);
  j["theta_deg"] = rad_to_deg(m.final_pose.theta_rad);
  if (m.target) {
    j["target"] = {{"x_mm", m_to_mm(m.target->x_m)},
                   {"y_mm", m_to_mm(m.target->y_m)},
                   {"theta_deg", rad_to_deg(m.target->theta_rad)}};
  } else {
    j["target"] = nullptr;
  }
  j["err_x_mm"] = opt_json(m.err_x_m, 1e3);
  j["err_y_mm"] = opt_json(m.err_y_m, 1e3);
  j["err_theta_deg"] = opt_json(m.err_theta_rad, 180.0 / geometry::kPi);
  j["inside_box"] = m.inside_box ? nlohmann::ordered_json(*m.inside_box) : nlohmann::ordered_json(nullptr);
  j["moved_by"] = moved_by ? nlohmann::ordered_json(*moved_by) : nlohmann::ordered_json(nullptr);
  return j;
}

}  // namespace

std::vector<ObjectMetrics> final_metrics(const sim::SimRobot& robot, const sim::Scene& scene,
                                         const bt::Blackboard& bb) {
  const auto boxes = box_interiors(scene.walls);
  std::vector<ObjectMetrics> metrics;
  const std::size_t n = robot.world().object_count();
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& name = robot.world().object_name(i);
    metrics.push_back(object_metrics(name, robot.world().object_spec(i), robot.world().object_pose(i),
                                     object_target(bb, name, n), boxes));
  }
  return metrics;
}

std::string status_word(db::TrialStatus status) {
  switch (status) {
    case db::TrialStatus::kSuccess: return "SUCCESS";
    case db::TrialStatus::kFault: return "FAULT";
    default: return "FAILURE";
  }
}

void print_sim_json(const SimTrialReport& report) {
  const bool success = report.status == db::TrialStatus::kSuccess;
  nlohmann::ordered_json out;
  out["status"] = success ? "SUCCESS" : "FAILURE";
  out["ticks"] = report.ticks;
  out["sim_time_s"] = report.sim_time_s;
  out["wall_time_s"] = report.wall_time_s;
  out["realism"] = report.realism;
  nlohmann::ordered_json objects = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < report.metrics.size(); ++i) {
    objects.push_back(object_json(report.metrics[i], i < report.moved_by.size() ? report.moved_by[i] : std::nullopt));
  }
  out["objects"] = objects;
  out["reason"] = success ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(report.reason);
  fmt::print("{}\n", out.dump());
}

void print_sim_text(const SimTrialReport& report) {
  const bool success = report.status == db::TrialStatus::kSuccess;
  const double sim_s = report.sim_time_s, wall_s = report.wall_time_s;
  fmt::print("{} after {} ticks: {:.2f} s simulated in {:.2f} s wall ({:.0f}x real time), realism {}\n",
             success ? "SUCCESS" : "FAILURE", report.ticks, sim_s, wall_s, wall_s > 0 ? sim_s / wall_s : 0.0,
             report.realism);
  if (!success) fmt::print("reason: {}\n", report.reason);
  for (const ObjectMetrics& m : report.metrics) {
    fmt::print("  {:<10} at ({:7.1f}, {:7.1f}) mm {:6.1f} deg", m.name, m_to_mm(m.final_pose.x_m),
               m_to_mm(m.final_pose.y_m), rad_to_deg(m.final_pose.theta_rad));
    if (m.err_x_m) fmt::print("  error x {:+.1f} mm y {:+.1f} mm", m_to_mm(*m.err_x_m), m_to_mm(*m.err_y_m));
    if (m.err_theta_rad) fmt::print(" theta {:+.1f} deg", rad_to_deg(*m.err_theta_rad));
    if (m.inside_box) fmt::print("  {}", *m.inside_box ? "inside the box" : "NOT inside the box");
    fmt::print("\n");
  }
}

}  // namespace c2f::app
