#include "app/sim_backend.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "app/commands.hpp"
#include "app/executor.hpp"
#include "app/run_setup.hpp"
#include "app/running_node.hpp"
#include "app/skill_event_rows.hpp"
#include "app/trial_caption.hpp"
#include "app/task_validation.hpp"
#include "app/trial_metrics.hpp"
#include "app/trial_reason.hpp"
#include "bt/console_logger.hpp"
#include "bt/factory.hpp"
#include "bt/load_error.hpp"
#include "db/bt_observer.hpp"
#include "db/database.hpp"
#include "viz/plot_trial.hpp"
#include "db/trial_logger.hpp"
#include "geometry/units.hpp"
#include "nodes/pose_ports.hpp"
#include "nodes/register_skills.hpp"
#include "sim/input_error.hpp"
#include "sim/overview_renderer.hpp"
#include "sim/sim_robot.hpp"

#ifndef C2F_DATA_DIR_BUILD
#define C2F_DATA_DIR_BUILD "."
#endif
#ifndef C2F_DATA_DIR_INSTALL
#define C2F_DATA_DIR_INSTALL "/usr/local/share/c2f"
#endif

namespace c2f::app {
namespace {

using geometry::m_to_mm;
using geometry::rad_to_deg;


/// The skills' events, with the ground truth the harness adds: kept for the picture and the
/// database.
class Recorder final : public nodes::SkillEventSink {
 public:
  explicit Recorder(sim::SimRobot& robot) : robot_(robot) {}
  /// Where the rows go from now on (nullptr: nowhere).
  void set_logger(db::TrialLogger* logger) { logger_ = logger; }

  struct Point {
    std::size_t object;
    Eigen::Vector2d p;
    int stage;
  };

  void on_skill_event(const nodes::SkillEventRecord& e) override {
    std::optional<db::SkillEvent> row = rows_.row(e);
    if (logger_ != nullptr && row) logger_->log_skill_event(*row);
  }

  void on_localisation(const nodes::LocalisationRecord& l) override {
    if (logger_ == nullptr) return;
    db::Localisation row = localisation_row(l);
    const std::size_t i = nearest_object(l.estimate.position());
    const geometry::Pose2 truth = robot_.world().object_pose(i);
    const auto period = metric_symmetry(robot_.world().object_spec(i));
    if (period) row.estimate_theta_deg = rad_to_deg(l.estimate.theta_rad);
    row.truth = pose_mm(truth);
    if (auto e = geometry::symmetric_angle_error(l.estimate.theta_rad, truth.theta_rad, period)) {
      row.error_theta_deg = rad_to_deg(*e);
    }
    logger_->log_localisation(row);
  }

  void on_push_sample(const nodes::PushSampleRecord& s) override {
    ++pushes_;
    const std::size_t i = nearest_object(s.object_estimate.position());
    const geometry::Pose2 truth = robot_.world().object_pose(i);
    trail_.push_back({i, truth.position(), s.stage});
    note_movement(s.node_path);
    if (logger_ != nullptr) {
      db::Sample row = sample_row(s, pose_mm(truth));
      if (robot_.world().object_count() > 1) row.object_index = static_cast<int>(i);
      logger_->log_sample(row);
    }
  }

  const std::vector<Point>& trail() const { return trail_; }
  /// The subtree (the pushing node's path without its last element) whose pushes moved object
  /// `i` farthest (ground truth); nullopt when no push moved it.
  std::optional<std::string> moved_by(std::size_t i) const {
    if (i >= travel_.size() || travel_[i].empty()) return std::nullopt;
    const auto best = std::max_element(travel_[i].begin(), travel_[i].end(),
                                       [](const auto& a, const auto& b) { return a.second < b.second; });
    return best->first;
  }
  std::int64_t pushes() const { return pushes_; }

 private:
  std::size_t nearest_object(const Eigen::Vector2d& p) const {
    std::size_t best = 0;
    double best_d = 1e9;
    for (std::size_t i = 0; i < robot_.world().object_count(); ++i) {
      const double d = (robot_.world().object_pose(i).position() - p).norm();
      if (d < best_d) best_d = d, best = i;
    }
    return best;
  }

  /// Adds each object's ground-truth travel since the last push sample to the pushing subtree.
  void note_movement(const std::string& node_path) {
    const std::size_t n = robot_.world().object_count();
    last_pose_.resize(n, std::nullopt);
    travel_.resize(n);
    const auto cut = node_path.rfind('/');
    const std::string subtree = cut == std::string::npos ? node_path : node_path.substr(0, cut);
    for (std::size_t j = 0; j < n; ++j) {
      const Eigen::Vector2d p = robot_.world().object_pose(j).position();
      if (last_pose_[j] && (p - *last_pose_[j]).norm() > 1e-4) travel_[j][subtree] += (p - *last_pose_[j]).norm();
      last_pose_[j] = p;
    }
  }

  sim::SimRobot& robot_;
  db::TrialLogger* logger_ = nullptr;
  std::vector<std::optional<Eigen::Vector2d>> last_pose_;
  std::vector<std::map<std::string, double>> travel_;
  SkillEventRows rows_;
  std::vector<Point> trail_;
  std::int64_t pushes_ = 0;
};

/// Each object's target: the root blackboard's "<name>_target", else "target" for a scene with
/// one object.
std::optional<geometry::Pose2> object_target(const bt::Blackboard& bb, const std::string& name, std::size_t count) {
  for (const std::string& key : {name + "_target", count == 1 ? std::string("target") : std::string()}) {
    if (key.empty() || !bb.get_entry(key)) continue;
    try {
      if (auto p = bb.get<geometry::Pose2>(key)) return p;
    } catch (const std::exception&) {
    }
  }
  return std::nullopt;
}

/// The overview with each object's path coloured by stage (the stage colours of `c2f db plot`)
/// and each object's target. Every stage has a legend entry, so a video's frames keep one size.
cv::Mat render_picture(const sim::SimRobot& robot, const std::vector<Recorder::Point>& trail,
                       const std::vector<std::optional<geometry::Pose2>>& targets,
                       const sim::OverviewCaption& caption) {
  // BGR: grey, red, blue, green.
  const cv::Scalar stage_colour[4] = {{150, 150, 150}, {0, 0, 230}, {230, 60, 0}, {0, 170, 0}};
  const char* const stage_label[4] = {"object path, other", "object path, stage 1", "object path, stage 2",
                                      "object path, stage 3"};
  std::vector<sim::Overlay> overlays;
  for (int stage = 1; stage <= 3; ++stage) overlays.push_back({{}, stage_colour[stage], 2, true, stage_label[stage]});
  std::map<std::size_t, Eigen::Vector2d> last;
  for (const Recorder::Point& p : trail) {
    auto it = last.find(p.object);
    if (it == last.end()) {
      last[p.object] = p.p;
      continue;
    }
    if ((p.p - it->second).norm() < 0.004) continue;
    const int stage = std::clamp(p.stage, 0, 3);
    overlays.push_back({{it->second, p.p}, stage_colour[stage], 2, true, stage_label[stage]});
    it->second = p.p;
  }
  std::vector<sim::PoseMarker> markers;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (!targets[i]) continue;
    markers.push_back(
        {robot.world().object_spec(i), *targets[i], sim::kTargetColour, robot.world().object_name(i) + " target"});
  }
  sim::OverviewCaption titled = caption;  // every picture names the realism profile in force
  titled.title += (titled.title.empty() ? "realism " : ", realism ") + sim::realism_label(robot.realism());
  return sim::render_overview(robot.world().snapshot(), overlays, markers, titled);
}

/// Object `i`'s row of trial_objects: its initial pose (the world's start), target, errors.
db::ObjectResult object_result(const sim::SimRobot& robot, std::size_t i, const geometry::Pose2& initial,
                               const ObjectMetrics& m, const Recorder& recorder) {
  db::ObjectResult o;
  o.index = static_cast<int>(i);
  o.name = m.name;
  o.type = robot.world().object_spec(i).name;
  for (const auto& v : robot.world().object_spec(i).footprint_m) o.outline_mm.emplace_back(m_to_mm(v.x()), m_to_mm(v.y()));
  o.initial = pose_mm(initial);
  if (m.target) o.target = pose_mm(*m.target);
  o.final_pose = pose_mm(m.final_pose);
  if (m.err_x_m) o.error_x_mm = m_to_mm(*m.err_x_m);
  if (m.err_y_m) o.error_y_mm = m_to_mm(*m.err_y_m);
  if (m.err_theta_rad) o.error_theta_deg = rad_to_deg(*m.err_theta_rad);
  o.inside_box = m.inside_box;
  o.moved_by = recorder.moved_by(i);
  return o;
}

nlohmann::ordered_json opt_json(const std::optional<double>& v, double scale) {
  return v ? nlohmann::ordered_json(*v * scale) : nlohmann::ordered_json(nullptr);
}

}  // namespace

CLI::Validator picture_path() {
  return CLI::Validator([](std::string& path) { return viz::image_path_problem(path); }, "PNG");
}

CLI::Validator video_path() {
  return CLI::Validator([](std::string& path) { return sim::video_path_problem(path); }, "MP4");
}

void add_sim_options(CLI::App& cmd, SimRunOptions& o) {
  cmd.add_option("--scene", o.scene_file, "Scene XML (sim backend)");
  cmd.add_option("--seed", o.seed, "Seed of the scene's randomisation and sensor noise (sim)")->capture_default_str()
      ->check(seed_range());
  cmd.add_option("--plot", o.plot_file, "Write the overview with the trajectories to this PNG (sim)")
      ->check(picture_path());
  cmd.add_option("--video", o.video_file, "Write an overview video, H.264 .mp4 (sim)")->check(video_path());
  cmd.add_option("--object", o.object, "Use this catalogue object as the scene's first object (sim)");
  cmd.add_option("--initial", o.initial, "Place the first object at this named <InitialPose> (sim)");
  cmd.add_option("--db", o.db_file, "Trial database to log to (sim)")->capture_default_str();
  cmd.add_flag("--no-db", o.no_db, "Do not log to the trial database (sim)");
  cmd.add_option("--method", o.method, "Method recorded in the trial row (sim)")->capture_default_str();
  add_realism_option(cmd, o.realism);
}

void add_realism_option(CLI::App& cmd, std::string& realism) {
  cmd.add_option("--realism", realism, "Simulator error model: ideal | realistic (default: the scene's <Realism>)")
      ->check(CLI::IsMember({"ideal", "realistic"}));
}

std::string find_data_file(const std::string& relative) {
  namespace fs = std::filesystem;
  for (const fs::path& base : {fs::path(C2F_DATA_DIR_BUILD), fs::path(C2F_DATA_DIR_INSTALL), fs::current_path()}) {
    if (fs::exists(base / relative)) return (base / relative).string();
  }
  return relative;
}

int run_sim(const RunRequest& req, const SimRunOptions& o) {
  const auto wall_start = std::chrono::steady_clock::now();
  if (o.scene_file.empty()) throw SimBadInput{"--backend sim needs --scene SCENE.xml"};
  sim::Scene scene;
  try {
    scene = sim::load_scene(o.scene_file);
    if (!o.object.empty()) {
      if (scene.objects.empty()) throw SimBadInput{fmt::format("{}: --object: the scene has no object", o.scene_file)};
      sim::set_object_type(scene, 0, o.object);
    }
    if (!o.initial.empty()) sim::set_object_at_initial_pose(scene, 0, o.initial);
    if (!o.realism.empty()) sim::set_realism_profile(scene, o.realism);
  } catch (const sim::InputError& e) {
    throw SimBadInput{e.what()};
  }
  // The same checks as `c2f validate TREE --scene SCENE`, before anything is logged or moves.
  if (const auto problems = task_problem_lines(req.tree_file, &scene, req.sets); !problems.empty()) {
    throw SimBadInput{fmt::format("{}", fmt::join(problems, "\n"))};
  }
  const std::string realism = sim::realism_label(scene.realism);
  auto robot = std::make_unique<sim::SimRobot>(scene, o.seed);
  std::vector<geometry::Pose2> initial_poses;
  for (std::size_t i = 0; i < robot->world().object_count(); ++i) initial_poses.push_back(robot->world().object_pose(i));

  auto context = std::make_shared<nodes::SkillContext>();
  context->robot = robot.get();
  context->models_dir = find_data_file("models");
  context->workspace.x_min_m = scene.table.x_min_m;
  context->workspace.x_max_m = scene.table.x_max_m;
  context->workspace.y_min_m = scene.table.y_min_m;
  context->workspace.y_max_m = scene.table.y_max_m;
  context->workspace.radius_min_m = robot->arm().workspace().radius_min_m;
  context->workspace.radius_max_m = robot->arm().workspace().radius_max_m;
  Recorder recorder(*robot);
  context->events = &recorder;

  auto clock = std::make_shared<bt::ManualClock>(robot->now_s());
  bt::Factory factory;
  factory.set_clock(clock);
  nodes::register_skills(factory, context);
  bt::Tree tree = load_run_tree(factory, req.tree_file);
  // Each <Target name> is a root entry of that name (written once, in the scene); <Blackboard>
  // entries may override them.
  write_blackboard(tree, initial_blackboard(&scene, {}), o.scene_file + ": <Target>/<Blackboard>");
  write_blackboard(tree, req.sets, "--set");

  const std::size_t object_count = robot->world().object_count();
  std::vector<std::optional<geometry::Pose2>> targets;
  for (std::size_t i = 0; i < object_count; ++i) {
    targets.push_back(object_target(*tree.root_blackboard(), robot->world().object_name(i), object_count));
  }
  TrialLabel label{std::nullopt, 0, req.tree_file, o.scene_file, o.seed};
  std::unique_ptr<sim::VideoRecorder> video;
  if (!o.video_file.empty()) {
    try {
      video = std::make_unique<sim::VideoRecorder>(o.video_file, 25.0);
      video->open(render_picture(*robot, recorder.trail(), targets, {}).size());
    } catch (const std::exception& e) {
      throw SimBadInput{e.what()};
    }
  }

  // Every input is valid: only now is the database opened and the run row written.
  std::optional<RunLog> log;
  if (!o.no_db) {
    db::RunInfo run;
    run.command = req.command_line;
    run.tree_file = req.tree_file;
    run.tree_xml = read_text(req.tree_file);
    run.scene_file = o.scene_file;
    run.scene_xml = read_text(o.scene_file);
    run.backend = "sim";
    run.seed = static_cast<std::int64_t>(o.seed);
    run.realism = realism;
    log.emplace(o.db_file, run);
  }
  db::TrialLogger* logger = log ? &log->logger() : nullptr;
  recorder.set_logger(logger);
  if (logger) label.run_id = logger->run_id();

  std::shared_ptr<db::BtTransitionLogger> observer;
  if (logger) {
    observer = std::make_shared<db::BtTransitionLogger>(*logger);
    tree.add_observer(observer);
    db::TrialInfo info;
    info.trial_index = 0;
    info.method = o.method;
    info.object = robot->world().object_count() == 1 ? robot->world().object_spec(0).name : "task";
    info.seed = static_cast<std::int64_t>(o.seed);
    if (robot->world().object_count() >= 1) {
      for (const auto& v : robot->world().object_spec(0).footprint_m) info.outline_mm.emplace_back(m_to_mm(v.x()), m_to_mm(v.y()));
      info.initial = pose_mm(robot->world().object_pose(0));
      if (auto t = object_target(*tree.root_blackboard(), robot->world().object_name(0), robot->world().object_count())) {
        info.target = pose_mm(*t);
      }
    }
    logger->begin_trial(info);
  }
  if (req.verbose) tree.add_observer(std::make_shared<bt::ConsoleLogger>(req.json ? stderr : stdout));

  auto running = std::make_shared<RunningNode>();
  if (video) {
    tree.add_observer(running);
    video->write(render_picture(*robot, recorder.trail(), targets, frame_caption(label, robot->now_s(), "")));
  }
  ExecutorOptions options;
  options.tick_period_s = req.tick_period_s;
  options.max_ticks = req.max_ticks > 0 ? req.max_ticks : static_cast<std::int64_t>(600.0 / req.tick_period_s);
  Executor executor(tree, clock, options);
  std::int64_t tick = 0;
  const int frame_every = std::max(1, static_cast<int>(std::lround(0.04 / req.tick_period_s)));
  executor.set_between_ticks([&](double period_s) {
    robot->advance(period_s);
    if (video && tick % frame_every == 0) {
      video->write(render_picture(*robot, recorder.trail(), targets,
                                  frame_caption(label, robot->now_s(), running->describe())));
    }
    ++tick;
  });
  const RunMonitor monitor(req.monitor, tree, factory, executor);  // --realtime, --groot
  ExecutionResult result;
  std::string error;
  try {
    result = executor.run();
  } catch (const std::exception& e) {
    error = fmt::format("{}: error while ticking: {}", req.tree_file, e.what());
    result = executor.progress();  // the ticks reached, for the fault's row and --json
    result.status = bt::NodeStatus::kFailure;
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const double sim_s = robot->now_s();

  const std::string reason = trial_reason(error, robot->fault(), result, context->last_failure);

  const auto boxes = box_interiors(scene.walls);
  std::vector<ObjectMetrics> metrics;
  const std::size_t n = robot->world().object_count();
  for (std::size_t i = 0; i < n; ++i) {
    metrics.push_back(object_metrics(robot->world().object_name(i), robot->world().object_spec(i),
                                     robot->world().object_pose(i),
                                     object_target(*tree.root_blackboard(), robot->world().object_name(i), n), boxes));
  }
  const bool success = result.status == bt::NodeStatus::kSuccess && error.empty() && robot->fault().empty();

  const std::string status = success ? "SUCCESS" : (robot->fault().empty() ? "FAILURE" : "FAULT");
  std::vector<std::optional<geometry::Pose2>> final_targets;
  for (const ObjectMetrics& m : metrics) final_targets.push_back(m.target);
  const auto final_picture = [&] {
    return render_picture(*robot, recorder.trail(), final_targets, final_caption(label, status, reason));
  };
  if (video) {
    const cv::Mat last = final_picture();
    for (int i = 0; i < 25; ++i) video->write(last);  // the outcome held for a second
    video->close();
  }
  if (!o.plot_file.empty()) {
    if (!cv::imwrite(o.plot_file, final_picture())) {
      throw SimBadInput{fmt::format("--plot {}: cannot write the image", o.plot_file)};
    }
  }
  if (logger) {
    db::TrialResult r;
    r.final_pose = pose_mm(metrics.empty() ? geometry::Pose2{} : metrics[0].final_pose);
    if (!metrics.empty()) {
      if (metrics[0].err_x_m) r.error_x_mm = m_to_mm(*metrics[0].err_x_m);
      if (metrics[0].err_y_m) r.error_y_mm = m_to_mm(*metrics[0].err_y_m);
      if (metrics[0].err_theta_rad) r.error_theta_deg = rad_to_deg(*metrics[0].err_theta_rad);
    }
    r.status = success ? db::TrialStatus::kSuccess : (robot->fault().empty() ? db::TrialStatus::kFailure : db::TrialStatus::kFault);
    r.reason = reason;
    r.sim_time_s = sim_s;
    r.wall_time_s = wall_s;
    r.ticks = result.ticks;
    r.pushes = recorder.pushes();
    if (n > 1) {
      for (std::size_t i = 0; i < n; ++i) logger->log_object_result(object_result(*robot, i, initial_poses[i], metrics[i], recorder));
    }
    log->finish(r, success);
  }

  if (req.json) {
    nlohmann::ordered_json out;
    out["status"] = success ? "SUCCESS" : "FAILURE";
    out["ticks"] = result.ticks;
    out["sim_time_s"] = sim_s;
    out["wall_time_s"] = wall_s;
    out["realism"] = realism;
    nlohmann::ordered_json objects = nlohmann::ordered_json::array();
    for (const ObjectMetrics& m : metrics) {
      nlohmann::ordered_json j;
      j["name"] = m.name;
      j["x_mm"] = m_to_mm(m.final_pose.x_m);
      j["y_mm"] = m_to_mm(m.final_pose.y_m);
      j["theta_deg"] = rad_to_deg(m.final_pose.theta_rad);
      if (m.target) {
        j["target"] = {{"x_mm", m_to_mm(m.target->x_m)}, {"y_mm", m_to_mm(m.target->y_m)}, {"theta_deg", rad_to_deg(m.target->theta_rad)}};
      } else {
        j["target"] = nullptr;
      }
      j["err_x_mm"] = opt_json(m.err_x_m, 1e3);
      j["err_y_mm"] = opt_json(m.err_y_m, 1e3);
      j["err_theta_deg"] = opt_json(m.err_theta_rad, 180.0 / geometry::kPi);
      j["inside_box"] = m.inside_box ? nlohmann::ordered_json(*m.inside_box) : nlohmann::ordered_json(nullptr);
      const auto moved_by = recorder.moved_by(static_cast<std::size_t>(&m - metrics.data()));
      j["moved_by"] = moved_by ? nlohmann::ordered_json(*moved_by) : nlohmann::ordered_json(nullptr);
      objects.push_back(j);
    }
    out["objects"] = objects;
    out["reason"] = success ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(reason);
    fmt::print("{}\n", out.dump());
  } else {
    fmt::print("{} after {} ticks: {:.2f} s simulated in {:.2f} s wall ({:.0f}x real time), realism {}\n",
               success ? "SUCCESS" : "FAILURE", result.ticks, sim_s, wall_s, wall_s > 0 ? sim_s / wall_s : 0.0, realism);
    if (!success) fmt::print("reason: {}\n", reason);
    for (const ObjectMetrics& m : metrics) {
      fmt::print("  {:<10} at ({:7.1f}, {:7.1f}) mm {:6.1f} deg", m.name, m_to_mm(m.final_pose.x_m),
                 m_to_mm(m.final_pose.y_m), rad_to_deg(m.final_pose.theta_rad));
      if (m.err_x_m) fmt::print("  error x {:+.1f} mm y {:+.1f} mm", m_to_mm(*m.err_x_m), m_to_mm(*m.err_y_m));
      if (m.err_theta_rad) fmt::print(" theta {:+.1f} deg", rad_to_deg(*m.err_theta_rad));
      if (m.inside_box) fmt::print("  {}", *m.inside_box ? "inside the box" : "NOT inside the box");
      fmt::print("\n");
    }
    if (!o.plot_file.empty()) fmt::print("picture: {}\n", o.plot_file);
    if (logger) fmt::print("logged to {} (run {})\n", o.db_file, logger->run_id());
  }
  return success ? 0 : 1;
}

}  // namespace c2f::app
