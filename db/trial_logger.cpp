#include "db/trial_logger.hpp"

#include <fmt/format.h>

#include <ctime>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <utility>

#ifndef C2F_DB_VERSION
#define C2F_DB_VERSION "unknown"
#endif

namespace c2f::db {
namespace {

enum StatementIndex { kTrial, kTransition, kSkillEvent, kLocalisation, kSample, kObject };

std::string outline_json(const std::vector<std::pair<double, double>>& outline_mm) {
  if (outline_mm.empty()) return {};
  nlohmann::json points = nlohmann::json::array();
  for (const auto& [x, y] : outline_mm) points.push_back({x, y});
  return points.dump();
}

void bind_pose(Statement& statement, int first, const std::optional<PlanarPoseMm>& pose) {
  if (pose) {
    statement.bind(first, pose->x_mm).bind(first + 1, pose->y_mm).bind(first + 2, pose->theta_deg);
  } else {
    statement.bind_null(first).bind_null(first + 1).bind_null(first + 2);
  }
}

const char* to_sql(RunStatus status) {
  switch (status) {
    case RunStatus::kFinished: return "finished";
    case RunStatus::kFailed: return "failed";
    case RunStatus::kAborted: return "aborted";
  }
  return "aborted";
}

}  // namespace

std::string to_string(TrialStatus status) {
  switch (status) {
    case TrialStatus::kSuccess: return "success";
    case TrialStatus::kFailure: return "failure";
    case TrialStatus::kFault: return "fault";
    case TrialStatus::kAborted: return "aborted";
  }
  return "aborted";
}

std::optional<TrialStatus> parse_trial_status(const std::string& text) {
  for (const auto status : {TrialStatus::kSuccess, TrialStatus::kFailure, TrialStatus::kFault, TrialStatus::kAborted}) {
    if (to_string(status) == text) return status;
  }
  return std::nullopt;
}

std::string utc_now_iso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

TrialLogger::TrialLogger(Database& database, const RunInfo& run) : database_(&database) {
  Statement insert = database.prepare(
      "INSERT INTO runs (command, tree_file, tree_xml, scene_file, scene_xml, backend, seed, version, started_at, "
      "status, realism) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, 'running', ?10)");
  insert.bind(1, run.command).bind(2, run.tree_file).bind(3, run.tree_xml).bind(4, run.scene_file);
  insert.bind(5, run.scene_xml).bind(6, run.backend).bind(7, run.seed);
  insert.bind(8, run.version.empty() ? std::string(C2F_DB_VERSION) : run.version);
  insert.bind(9, run.started_at.empty() ? utc_now_iso8601() : run.started_at);
  if (run.realism.empty())
    insert.bind_null(10);
  else
    insert.bind(10, run.realism);
  insert.run();
  run_id_ = sqlite3_last_insert_rowid(database.handle());
  prepare_statements();
}

TrialLogger::TrialLogger(Database& database, std::int64_t run_id) : database_(&database), run_id_(run_id) {
  prepare_statements();
}

TrialLogger TrialLogger::resume(Database& database, std::int64_t run_id) {
  Statement update = database.prepare("UPDATE runs SET status = 'running', finished_at = NULL WHERE id = ?1");
  update.bind(1, run_id).run();
  if (sqlite3_changes(database.handle()) != 1) {
    throw DbError(fmt::format("{}: no run {} to resume", database.path(), run_id));
  }
  return TrialLogger(database, run_id);
}

TrialLogger::TrialLogger(TrialLogger&& other) noexcept
    : database_(other.database_),
      run_id_(other.run_id_),
      run_closed_(std::exchange(other.run_closed_, true)),
      trial_open_(std::exchange(other.trial_open_, false)),
      dropped_rows_(other.dropped_rows_),
      buffer_(std::move(other.buffer_)),
      statements_(std::move(other.statements_)) {}

TrialLogger::~TrialLogger() {
  if (run_closed_) return;
  try {
    finish_run(RunStatus::kAborted);
  } catch (const std::exception&) {
    // Best effort: a run left 'running' reads as interrupted, which it was.
  }
}

void TrialLogger::prepare_statements() {
  statements_.clear();
  statements_.push_back(database_->prepare(
      "INSERT INTO trials (run_id, trial_index, method, object, position_index, orientation_index, seed, "
      "object_outline, initial_x_mm, initial_y_mm, initial_theta_deg, target_x_mm, target_y_mm, target_theta_deg, "
      "final_x_mm, final_y_mm, final_theta_deg, error_x_mm, error_y_mm, error_theta_deg, status, reason, "
      "sim_time_s, wall_time_s, ticks, pushes) VALUES (?1, CASE WHEN ?2 >= 0 THEN ?2 ELSE (SELECT "
      "COALESCE(MAX(trial_index), -1) + 1 FROM trials WHERE run_id = ?1) END, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, "
      "?12, ?13, "
      "?14, ?15, ?16, ?17, ?18, ?19, ?20, ?21, ?22, ?23, ?24, ?25, ?26)"));
  statements_.push_back(
      database_->prepare("INSERT INTO transitions (trial_id, seq, time_s, uid, path, type, previous, current) "
                         "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)"));
  statements_.push_back(database_->prepare(
      "INSERT INTO skill_events (trial_id, seq, path, skill, stage, start_time_s, end_time_s, result, details) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)"));
  statements_.push_back(database_->prepare(
      "INSERT INTO localisations (trial_id, seq, time_s, kind, est_x_mm, est_y_mm, est_theta_deg, true_x_mm, "
      "true_y_mm, true_theta_deg, error_theta_deg) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)"));
  statements_.push_back(database_->prepare(
      "INSERT INTO samples (trial_id, seq, time_s, ee_x_mm, ee_y_mm, ee_z_mm, ee_r_deg, object_x_mm, object_y_mm, "
      "object_theta_deg, stage, contact_depth_mm, contact_angle_deg, object_index) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14)"));
  statements_.push_back(database_->prepare(
      "INSERT INTO trial_objects (trial_id, object_index, name, type, object_outline, initial_x_mm, initial_y_mm, "
      "initial_theta_deg, target_x_mm, target_y_mm, target_theta_deg, final_x_mm, final_y_mm, final_theta_deg, "
      "error_x_mm, error_y_mm, error_theta_deg, inside_box, moved_by) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18, ?19)"));
}

std::set<int> TrialLogger::completed_trial_indices() {
  Statement select = database_->prepare("SELECT trial_index FROM trials WHERE run_id = ?1");
  select.bind(1, run_id_);
  std::set<int> indices;
  while (select.step()) indices.insert(static_cast<int>(select.column_int(0)));
  return indices;
}

void TrialLogger::begin_trial(const TrialInfo& info) {
  if (trial_open_) throw std::logic_error("TrialLogger::begin_trial: a trial is already open");
  if (run_closed_) throw std::logic_error("TrialLogger::begin_trial: the run is finished");
  buffer_.info = info;
  buffer_.transitions.clear();
  buffer_.skill_events.clear();
  buffer_.localisations.clear();
  buffer_.samples.clear();
  buffer_.objects.clear();
  trial_open_ = true;
}

void TrialLogger::log_transition(const TransitionRow& row) {
  if (trial_open_)
    buffer_.transitions.push_back(row);
  else
    ++dropped_rows_;
}

void TrialLogger::log_transition(TransitionRow&& row) {
  if (trial_open_)
    buffer_.transitions.push_back(std::move(row));
  else
    ++dropped_rows_;
}

void TrialLogger::log_skill_event(const SkillEvent& event) {
  if (event.result != "success" && event.result != "failure" && event.result != "halted" && event.result != "fault" &&
      event.result != "running") {
    throw DbError(fmt::format("skill event of {}: result '{}' is not success, failure, halted, fault or running",
                              event.path, event.result));
  }
  if (trial_open_)
    buffer_.skill_events.push_back(event);
  else
    ++dropped_rows_;
}

void TrialLogger::log_localisation(const Localisation& localisation) {
  if (localisation.kind != "coarse" && localisation.kind != "relocalise") {
    throw DbError(fmt::format("localisation kind '{}' is not coarse or relocalise", localisation.kind));
  }
  if (trial_open_)
    buffer_.localisations.push_back(localisation);
  else
    ++dropped_rows_;
}

void TrialLogger::log_sample(const Sample& sample) {
  if (trial_open_)
    buffer_.samples.push_back(sample);
  else
    ++dropped_rows_;
}

void TrialLogger::log_object_result(const ObjectResult& object) {
  if (trial_open_)
    buffer_.objects.push_back(object);
  else
    ++dropped_rows_;
}

void TrialLogger::discard_trial() {
  trial_open_ = false;
  buffer_ = Buffer{};
}

std::int64_t TrialLogger::end_trial(const TrialResult& result) {
  if (!trial_open_) throw std::logic_error("TrialLogger::end_trial: no trial is open");
  try {
    Transaction transaction(*database_);
    const std::int64_t trial_id = write_buffer(result);
    transaction.commit();
    discard_trial();
    return trial_id;
  } catch (...) {
    for (auto& statement : statements_) statement.reset();
    discard_trial();
    throw;
  }
}

std::int64_t TrialLogger::write_buffer(const TrialResult& result) {
  const TrialInfo& info = buffer_.info;
  Statement& trial = statements_[kTrial];
  trial.bind(1, run_id_).bind(2, info.trial_index).bind(3, info.method).bind(4, info.object);
  trial.bind(5, info.position_index).bind(6, info.orientation_index).bind(7, info.seed);
  const std::string outline = outline_json(info.outline_mm);
  if (outline.empty())
    trial.bind_null(8);
  else
    trial.bind(8, outline);
  bind_pose(trial, 9, info.initial);
  bind_pose(trial, 12, info.target);
  bind_pose(trial, 15, result.final_pose);
  trial.bind(18, result.error_x_mm).bind(19, result.error_y_mm).bind(20, result.error_theta_deg);
  trial.bind(21, to_string(result.status)).bind(22, result.reason).bind(23, result.sim_time_s);
  trial.bind(24, result.wall_time_s).bind(25, result.ticks).bind(26, result.pushes);
  trial.run();
  const std::int64_t trial_id = sqlite3_last_insert_rowid(database_->handle());

  Statement& transition = statements_[kTransition];
  std::int64_t seq = 0;
  for (const TransitionRow& row : buffer_.transitions) {
    transition.bind(1, trial_id).bind(2, seq++).bind(3, row.time_s).bind(4, static_cast<std::int64_t>(row.uid));
    transition.bind_static(5, row.path).bind_static(6, row.type).bind_static(7, row.previous);
    transition.bind_static(8, row.current);
    transition.run();
  }
  Statement& skill = statements_[kSkillEvent];
  seq = 0;
  for (const SkillEvent& event : buffer_.skill_events) {
    skill.bind(1, trial_id).bind(2, seq++).bind(3, event.path).bind(4, event.skill).bind(5, event.stage);
    skill.bind(6, event.start_time_s).bind(7, event.end_time_s).bind(8, event.result).bind(9, event.details);
    skill.run();
  }
  Statement& localisation = statements_[kLocalisation];
  seq = 0;
  for (const Localisation& row : buffer_.localisations) {
    localisation.bind(1, trial_id).bind(2, seq++).bind(3, row.time_s).bind(4, row.kind);
    localisation.bind(5, row.estimate_x_mm).bind(6, row.estimate_y_mm).bind(7, row.estimate_theta_deg);
    bind_pose(localisation, 8, row.truth);
    localisation.bind(11, row.error_theta_deg);
    localisation.run();
  }
  Statement& sample = statements_[kSample];
  seq = 0;
  for (const Sample& row : buffer_.samples) {
    sample.bind(1, trial_id).bind(2, seq++).bind(3, row.time_s).bind(4, row.ee_x_mm).bind(5, row.ee_y_mm);
    sample.bind(6, row.ee_z_mm).bind(7, row.ee_r_deg);
    bind_pose(sample, 8, row.object);
    sample.bind(11, row.stage).bind(12, row.contact_depth_mm).bind(13, row.contact_angle_deg);
    sample.bind(14, row.object_index);
    sample.run();
  }
  Statement& object = statements_[kObject];
  for (const ObjectResult& row : buffer_.objects) {
    object.bind(1, trial_id).bind(2, row.index).bind(3, row.name).bind(4, row.type);
    const std::string outline_text = outline_json(row.outline_mm);
    if (outline_text.empty())
      object.bind_null(5);
    else
      object.bind(5, outline_text);
    bind_pose(object, 6, row.initial);
    bind_pose(object, 9, row.target);
    bind_pose(object, 12, row.final_pose);
    object.bind(15, row.error_x_mm).bind(16, row.error_y_mm).bind(17, row.error_theta_deg);
    if (row.inside_box)
      object.bind(18, *row.inside_box ? 1 : 0);
    else
      object.bind_null(18);
    if (row.moved_by)
      object.bind(19, *row.moved_by);
    else
      object.bind_null(19);
    object.run();
  }
  return trial_id;
}

void TrialLogger::finish_run(RunStatus status) {
  if (run_closed_) return;
  if (trial_open_) discard_trial();
  Statement update = database_->prepare("UPDATE runs SET status = ?1, finished_at = ?2 WHERE id = ?3");
  update.bind(1, to_sql(status)).bind(2, utc_now_iso8601()).bind(3, run_id_).run();
  run_closed_ = true;
}

}  // namespace c2f::db
