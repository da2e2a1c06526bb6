#include "app/sim_backend.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "app/blackboard_target.hpp"
#include "app/commands.hpp"
#include "app/run_setup.hpp"
#include "app/running_node.hpp"
#include "app/sim_picture.hpp"
#include "app/sim_recorder.hpp"
#include "app/sim_report.hpp"
#include "app/sim_session.hpp"
#include "app/task_validation.hpp"
#include "app/trial_caption.hpp"
#include "app/trial_metrics.hpp"
#include "app/trial_reason.hpp"
#include "app/trial_session.hpp"
#include "geometry/units.hpp"
#include "sim/input_error.hpp"
#include "sim/overview_renderer.hpp"
#include "sim/sim_robot.hpp"
#include "viz/plot_trial.hpp"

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

/// The scene of --scene with --object, --initial and --realism applied, checked against the tree
/// and --set as `c2f validate TREE --scene SCENE` does, before anything is logged or moves.
sim::Scene load_run_scene(const RunRequest& req, const SimRunOptions& o) {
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
  if (const auto problems = task_problem_lines(req.tree_file, &scene, req.sets); !problems.empty()) {
    throw SimBadInput{fmt::format("{}", fmt::join(problems, "\n"))};
  }
  return scene;
}

/// Each object's target on the root blackboard (app/blackboard_target.hpp).
std::vector<std::optional<geometry::Pose2>> object_targets(const bt::Blackboard& bb, const sim::SimRobot& robot) {
  std::vector<std::optional<geometry::Pose2>> targets;
  const std::size_t n = robot.world().object_count();
  for (std::size_t i = 0; i < n; ++i) targets.push_back(object_target(bb, robot.world().object_name(i), n));
  return targets;
}

/// The trial row before it runs: the first object's type, outline, initial pose and target.
db::TrialInfo sim_trial_info(const SimRunOptions& o, const sim::SimRobot& robot,
                             const std::optional<geometry::Pose2>& target) {
  db::TrialInfo info;
  info.trial_index = 0;
  info.method = o.method;
  info.object = robot.world().object_count() == 1 ? robot.world().object_spec(0).name : "task";
  info.seed = static_cast<std::int64_t>(o.seed);
  if (robot.world().object_count() >= 1) {
    info.outline_mm = outline_mm(robot.world().object_spec(0));
    info.initial = pose_mm(robot.world().object_pose(0));
    if (target) info.target = pose_mm(*target);
  }
  return info;
}

/// The run row of a simulated run: the tree's, plus the scene, the seed and the realism profile.
db::RunInfo sim_run_info(const RunRequest& req, const SimRunOptions& o, const std::string& realism) {
  db::RunInfo run = run_info(req, "sim");
  run.scene_file = o.scene_file;
  run.scene_xml = read_text(o.scene_file);
  run.seed = static_cast<std::int64_t>(o.seed);
  run.realism = realism;
  return run;
}

/// --video: the recorder, opened at the picture's size; null without --video.
std::unique_ptr<sim::VideoRecorder> open_video(const std::string& file, const cv::Size& size) {
  if (file.empty()) return nullptr;
  try {
    auto video = std::make_unique<sim::VideoRecorder>(file, 25.0);
    video->open(size);
    return video;
  } catch (const std::exception& e) {
    throw SimBadInput{e.what()};
  }
}

/// Object `i`'s row of trial_objects: its initial pose (the world's start), target, errors.
db::ObjectResult object_result(const sim::SimRobot& robot, std::size_t i, const geometry::Pose2& initial,
                               const ObjectMetrics& m, const SimRecorder& recorder) {
  db::ObjectResult o;
  o.index = static_cast<int>(i);
  o.name = m.name;
  o.type = robot.world().object_spec(i).name;
  o.outline_mm = outline_mm(robot.world().object_spec(i));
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

/// The trial row after it ran; with several objects, one trial_objects row each.
void log_sim_result(RunLog& log, const SimTrialReport& report, const sim::SimRobot& robot,
                    const std::vector<geometry::Pose2>& initial_poses, const SimRecorder& recorder) {
  db::TrialResult r;
  r.final_pose = pose_mm(geometry::Pose2{});
  if (!report.metrics.empty()) set_pose_errors(r, report.metrics[0]);
  r.status = report.status;
  r.reason = report.reason;
  r.sim_time_s = report.sim_time_s;
  r.wall_time_s = report.wall_time_s;
  r.ticks = report.ticks;
  r.pushes = recorder.pushes();
  if (report.metrics.size() > 1) {
    for (std::size_t i = 0; i < report.metrics.size(); ++i) {
      log.logger().log_object_result(object_result(robot, i, initial_poses[i], report.metrics[i], recorder));
    }
  }
  log.finish(r, report.status == db::TrialStatus::kSuccess);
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
  cmd.add_option("--seed", o.seed, "Seed of the scene's randomisation and sensor noise (sim)")
      ->capture_default_str()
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

namespace {

/// What a finished run reports: the times, the status and its reason, each object's metrics.
SimTrialReport make_sim_report(sim::SimRobot& robot, const sim::Scene& scene, bt::Tree& tree,
                               const SimRecorder& recorder, TrialSession& session, const SessionResult& run,
                               const std::string& realism, double wall_time_s) {
  SimTrialReport report;
  report.wall_time_s = wall_time_s;
  report.sim_time_s = robot.now_s();
  report.ticks = run.execution.ticks;
  report.realism = realism;
  report.reason = trial_reason(run.error, robot.fault(), run.execution, session.context().last_failure);
  report.status = trial_status(run.execution, run.error, robot.fault());
  report.metrics = final_metrics(robot, scene, *tree.root_blackboard());
  for (std::size_t i = 0; i < report.metrics.size(); ++i) report.moved_by.push_back(recorder.moved_by(i));
  return report;
}

/// The outcome's picture: held for a second at the end of the video (then closed) and written
/// to --plot (when given).
void write_final_pictures(sim::VideoRecorder* video, const std::string& plot_file, const cv::Mat& last) {
  if (video) {
    for (int i = 0; i < 25; ++i) video->write(last);
    video->close();
  }
  if (!plot_file.empty() && !cv::imwrite(plot_file, last)) {
    throw SimBadInput{fmt::format("--plot {}: cannot write the image", plot_file)};
  }
}

}  // namespace

int run_sim(const RunRequest& req, const SimRunOptions& o) {
  const auto wall_start = std::chrono::steady_clock::now();
  const sim::Scene scene = load_run_scene(req, o);
  const std::string realism = sim::realism_label(scene.realism);
  sim::SimRobot robot(scene, o.seed);
  std::vector<geometry::Pose2> initial_poses;
  for (std::size_t i = 0; i < robot.world().object_count(); ++i) initial_poses.push_back(robot.world().object_pose(i));
  SimRecorder recorder(robot);
  TrialSession session(robot, sim_workspace(scene, robot), &recorder, find_data_file("models"));
  session.set_tree(load_run_tree(session.factory(), req.tree_file));
  bt::Tree& tree = session.tree();
  // Each <Target name> is a root entry of that name (written once, in the scene); <Blackboard>
  // entries may override them.
  write_blackboard(tree, initial_blackboard(&scene, {}), o.scene_file + ": <Target>/<Blackboard>");
  write_blackboard(tree, req.sets, "--set");
  const std::vector<std::optional<geometry::Pose2>> targets = object_targets(*tree.root_blackboard(), robot);
  TrialLabel label{std::nullopt, 0, req.tree_file, o.scene_file, o.seed};
  std::unique_ptr<sim::VideoRecorder> video =
      open_video(o.video_file, render_picture(robot, recorder.trail(), targets, {}).size());

  // Every input is valid: only now is the database opened and the run row written.
  const std::unique_ptr<RunLog> log = open_run_log(o, sim_run_info(req, o, realism));
  db::TrialLogger* logger = log ? &log->logger() : nullptr;
  recorder.set_logger(logger);
  observe_run(tree, logger, req);
  if (logger) {
    label.run_id = logger->run_id();
    logger->begin_trial(sim_trial_info(o, robot, targets.empty() ? std::nullopt : targets[0]));
  }
  auto running = std::make_shared<RunningNode>();
  if (video) {
    tree.add_observer(running);
    video->write(render_picture(robot, recorder.trail(), targets, frame_caption(label, robot.now_s(), "")));
  }
  std::int64_t tick = 0;
  const int frame_every = std::max(1, static_cast<int>(std::lround(0.04 / req.tick_period_s)));
  const SessionResult run = session.run(
      run_executor_options(req),
      [&](double period_s) {
        robot.advance(period_s);
        if (video && tick % frame_every == 0) {
          video->write(render_picture(robot, recorder.trail(), targets,
                                      frame_caption(label, robot.now_s(), running->describe())));
        }
        ++tick;
      },
      req.tree_file, &req.monitor);

  const SimTrialReport report =
      make_sim_report(robot, scene, tree, recorder, session, run, realism,
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());
  std::vector<std::optional<geometry::Pose2>> final_targets;
  for (const ObjectMetrics& m : report.metrics) final_targets.push_back(m.target);
  write_final_pictures(video.get(), o.plot_file,
                       render_picture(robot, recorder.trail(), final_targets,
                                      final_caption(label, status_word(report.status), report.reason)));
  if (log) log_sim_result(*log, report, robot, initial_poses, recorder);
  if (req.json) {
    print_sim_json(report);
  } else {
    print_sim_text(report);
    if (!o.plot_file.empty()) fmt::print("picture: {}\n", o.plot_file);
    if (logger) fmt::print("logged to {} (run {})\n", o.db_file, logger->run_id());
  }
  return report.status == db::TrialStatus::kSuccess ? 0 : 1;
}

}  // namespace c2f::app
