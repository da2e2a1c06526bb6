#include "db/queries.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

namespace c2f::db {
namespace {

constexpr const char* kTrialColumns =
    "id, run_id, trial_index, method, object, position_index, orientation_index, seed, object_outline, "
    "initial_x_mm, initial_y_mm, initial_theta_deg, target_x_mm, target_y_mm, target_theta_deg, "
    "final_x_mm, final_y_mm, final_theta_deg, error_x_mm, error_y_mm, error_theta_deg, status, reason, "
    "sim_time_s, wall_time_s, ticks, pushes";

std::optional<PlanarPoseMm> read_pose(const Statement& row, int first) {
  if (row.is_null(first) || row.is_null(first + 1)) return std::nullopt;
  return PlanarPoseMm{row.column_double(first), row.column_double(first + 1),
                      row.column_optional_double(first + 2).value_or(0.0)};
}

std::optional<int> read_optional_int(const Statement& row, int column) {
  if (row.is_null(column)) return std::nullopt;
  return static_cast<int>(row.column_int(column));
}

std::vector<std::pair<double, double>> read_outline(const std::string& text) {
  std::vector<std::pair<double, double>> outline;
  if (text.empty()) return outline;
  const nlohmann::json points = nlohmann::json::parse(text, nullptr, false);
  if (!points.is_array()) return outline;
  for (const auto& point : points) {
    if (point.is_array() && point.size() == 2 && point[0].is_number() && point[1].is_number()) {
      outline.emplace_back(point[0].get<double>(), point[1].get<double>());
    }
  }
  return outline;
}

TrialRow read_trial(const Statement& row) {
  TrialRow trial;
  trial.id = row.column_int(0);
  trial.run_id = row.column_int(1);
  trial.info.trial_index = static_cast<int>(row.column_int(2));
  trial.info.method = row.column_text(3);
  trial.info.object = row.column_text(4);
  trial.info.position_index = read_optional_int(row, 5);
  trial.info.orientation_index = read_optional_int(row, 6);
  trial.info.seed = row.column_optional_int(7);
  trial.info.outline_mm = read_outline(row.column_text(8));
  trial.info.initial = read_pose(row, 9);
  trial.info.target = read_pose(row, 12);
  trial.result.final_pose = read_pose(row, 15);
  trial.result.error_x_mm = row.column_optional_double(18);
  trial.result.error_y_mm = row.column_optional_double(19);
  trial.result.error_theta_deg = row.column_optional_double(20);
  trial.result.status = parse_trial_status(row.column_text(21)).value_or(TrialStatus::kAborted);
  trial.result.reason = row.column_text(22);
  trial.result.sim_time_s = row.column_optional_double(23).value_or(0.0);
  trial.result.wall_time_s = row.column_optional_double(24).value_or(0.0);
  trial.result.ticks = row.column_int(25);
  trial.result.pushes = row.column_int(26);
  return trial;
}

std::int64_t count_rows(Database& database, const char* table, std::int64_t trial_id) {
  Statement count = database.prepare(fmt::format("SELECT count(*) FROM {} WHERE trial_id = ?1", table));
  count.bind(1, trial_id);
  return count.step() ? count.column_int(0) : 0;
}

}  // namespace

std::vector<RunRow> list_runs(Database& database) {
  Statement select = database.prepare(
      "SELECT r.id, r.command, COALESCE(r.tree_file, ''), COALESCE(r.scene_file, ''), r.backend, r.version, "
      "r.started_at, r.seed, r.finished_at, r.status, COUNT(t.id), COALESCE(SUM(t.status = 'success'), 0) "
      "FROM runs AS r LEFT JOIN trials AS t ON t.run_id = r.id GROUP BY r.id ORDER BY r.id");
  std::vector<RunRow> runs;
  while (select.step()) {
    RunRow run;
    run.id = select.column_int(0);
    run.command = select.column_text(1);
    run.tree_file = select.column_text(2);
    run.scene_file = select.column_text(3);
    run.backend = select.column_text(4);
    run.version = select.column_text(5);
    run.started_at = select.column_text(6);
    run.seed = select.column_optional_int(7);
    if (!select.is_null(8)) run.finished_at = select.column_text(8);
    run.status = select.column_text(9);
    run.trials = select.column_int(10);
    run.successes = select.column_int(11);
    runs.push_back(std::move(run));
  }
  return runs;
}

std::vector<TrialRow> list_trials(Database& database, const TrialFilter& filter) {
  if (filter.status && !parse_trial_status(*filter.status)) {
    throw DbError(fmt::format("--status '{}': expected success, failure, fault or aborted", *filter.status));
  }
  Statement select = database.prepare(
      fmt::format("SELECT {} FROM trials WHERE (?1 IS NULL OR run_id = ?1) AND (?2 IS NULL OR object = ?2) "
                  "AND (?3 IS NULL OR method = ?3) AND (?4 IS NULL OR status = ?4) ORDER BY id",
                  kTrialColumns));
  select.bind(1, filter.run_id).bind(2, filter.object).bind(3, filter.method).bind(4, filter.status);
  std::vector<TrialRow> trials;
  while (select.step()) trials.push_back(read_trial(select));
  return trials;
}

void require_run(Database& database, std::int64_t run_id) {
  Statement select = database.prepare("SELECT count(*), min(id), max(id), sum(id = ?1) FROM runs");
  select.bind(1, run_id);
  select.step();
  if (select.column_int(3) > 0) return;
  if (select.column_int(0) == 0) {
    throw DbError(fmt::format("{}: no run {} (the database has no runs)", database.path(), run_id));
  }
  throw DbError(fmt::format("{}: no run {} (runs are {}..{}; see `c2f db runs`)", database.path(), run_id,
                            select.column_int(1), select.column_int(2)));
}

TrialRow get_trial(Database& database, std::int64_t trial_id) {
  Statement select = database.prepare(fmt::format("SELECT {} FROM trials WHERE id = ?1", kTrialColumns));
  select.bind(1, trial_id);
  if (!select.step()) throw DbError(fmt::format("{}: no trial {}", database.path(), trial_id));
  return read_trial(select);
}

std::vector<TransitionRow> trial_transitions(Database& database, std::int64_t trial_id) {
  Statement select = database.prepare(
      "SELECT time_s, uid, path, type, previous, current FROM transitions WHERE trial_id = ?1 ORDER BY seq");
  select.bind(1, trial_id);
  std::vector<TransitionRow> rows;
  while (select.step()) {
    rows.push_back({select.column_double(0), static_cast<std::uint16_t>(select.column_int(1)), select.column_text(2),
                    select.column_text(3), select.column_text(4), select.column_text(5)});
  }
  return rows;
}

std::vector<Sample> trial_samples(Database& database, std::int64_t trial_id) {
  Statement select = database.prepare(
      "SELECT time_s, ee_x_mm, ee_y_mm, ee_z_mm, ee_r_deg, object_x_mm, object_y_mm, object_theta_deg, stage, "
      "contact_depth_mm, contact_angle_deg, object_index FROM samples WHERE trial_id = ?1 ORDER BY seq");
  select.bind(1, trial_id);
  std::vector<Sample> rows;
  while (select.step()) {
    Sample sample;
    sample.time_s = select.column_double(0);
    sample.ee_x_mm = select.column_double(1);
    sample.ee_y_mm = select.column_double(2);
    sample.ee_z_mm = select.column_double(3);
    sample.ee_r_deg = select.column_double(4);
    sample.object = read_pose(select, 5);
    sample.stage = static_cast<int>(select.column_int(8));
    sample.contact_depth_mm = select.column_optional_double(9);
    sample.contact_angle_deg = select.column_optional_double(10);
    sample.object_index = read_optional_int(select, 11);
    rows.push_back(sample);
  }
  return rows;
}

std::vector<ObjectResult> trial_objects(Database& database, std::int64_t trial_id) {
  Statement select = database.prepare(
      "SELECT object_index, name, type, object_outline, initial_x_mm, initial_y_mm, initial_theta_deg, target_x_mm, "
      "target_y_mm, target_theta_deg, final_x_mm, final_y_mm, final_theta_deg, error_x_mm, error_y_mm, "
      "error_theta_deg, inside_box, moved_by FROM trial_objects WHERE trial_id = ?1 ORDER BY object_index");
  select.bind(1, trial_id);
  std::vector<ObjectResult> rows;
  while (select.step()) {
    ObjectResult o;
    o.index = static_cast<int>(select.column_int(0));
    o.name = select.column_text(1);
    o.type = select.column_text(2);
    o.outline_mm = read_outline(select.column_text(3));
    o.initial = read_pose(select, 4);
    o.target = read_pose(select, 7);
    o.final_pose = read_pose(select, 10);
    o.error_x_mm = select.column_optional_double(13);
    o.error_y_mm = select.column_optional_double(14);
    o.error_theta_deg = select.column_optional_double(15);
    if (!select.is_null(16)) o.inside_box = select.column_int(16) != 0;
    if (!select.is_null(17)) o.moved_by = select.column_text(17);
    rows.push_back(std::move(o));
  }
  return rows;
}

TrialDetail show_trial(Database& database, std::int64_t trial_id) {
  TrialDetail detail;
  detail.trial = get_trial(database, trial_id);
  detail.objects = trial_objects(database, trial_id);
  Statement skills = database.prepare(
      "SELECT path, skill, stage, start_time_s, end_time_s, result, details FROM skill_events "
      "WHERE trial_id = ?1 ORDER BY seq");
  skills.bind(1, trial_id);
  while (skills.step()) {
    SkillEvent event;
    event.path = skills.column_text(0);
    event.skill = skills.column_text(1);
    event.stage = read_optional_int(skills, 2);
    event.start_time_s = skills.column_double(3);
    event.end_time_s = skills.column_optional_double(4);
    event.result = skills.column_text(5);
    event.details = skills.column_text(6);
    detail.skills.push_back(std::move(event));
  }
  Statement localisations = database.prepare(
      "SELECT time_s, kind, est_x_mm, est_y_mm, est_theta_deg, true_x_mm, true_y_mm, true_theta_deg, "
      "error_theta_deg FROM localisations WHERE trial_id = ?1 ORDER BY seq");
  localisations.bind(1, trial_id);
  while (localisations.step()) {
    Localisation row;
    row.time_s = localisations.column_double(0);
    row.kind = localisations.column_text(1);
    row.estimate_x_mm = localisations.column_double(2);
    row.estimate_y_mm = localisations.column_double(3);
    row.estimate_theta_deg = localisations.column_optional_double(4);
    row.truth = read_pose(localisations, 5);
    row.error_theta_deg = localisations.column_optional_double(8);
    detail.localisations.push_back(row);
  }
  const std::vector<Sample> samples = trial_samples(database, trial_id);
  detail.samples = static_cast<std::int64_t>(samples.size());
  // Stages per object (samples of multi-object trials name theirs; -1: not named), in order of
  // the object's first sample.
  std::map<std::pair<int, int>, StageSummary> stages;
  std::map<int, int> object_order;
  const Sample* previous = nullptr;
  for (const Sample& sample : samples) {
    if (sample.stage >= 1) {
      const int object = sample.object_index.value_or(-1);
      object_order.try_emplace(object, static_cast<int>(object_order.size()));
      auto [it, inserted] = stages.try_emplace({object_order[object], sample.stage});
      StageSummary& stage = it->second;
      if (inserted) {
        stage.stage = sample.stage;
        stage.object_index = sample.object_index;
        stage.start_time_s = sample.time_s;
      }
      ++stage.samples;
      stage.end_time_s = sample.time_s;
      if (previous != nullptr && previous->stage == sample.stage && previous->object_index == sample.object_index) {
        stage.ee_path_mm += std::hypot(sample.ee_x_mm - previous->ee_x_mm, sample.ee_y_mm - previous->ee_y_mm);
        if (sample.object && previous->object) {
          stage.object_path_mm +=
              std::hypot(sample.object->x_mm - previous->object->x_mm, sample.object->y_mm - previous->object->y_mm);
        }
      }
    }
    previous = &sample;
  }
  for (const auto& [number, stage] : stages) detail.stages.push_back(stage);
  detail.transitions = count_rows(database, "transitions", trial_id);
  return detail;
}

}  // namespace c2f::db
