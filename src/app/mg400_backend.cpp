#include "app/mg400_backend.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "app/blackboard_target.hpp"
#include "app/commands.hpp"
#include "app/run_setup.hpp"
#include "app/skill_event_rows.hpp"
#include "app/trial_reason.hpp"
#include "app/trial_session.hpp"
#include "db/trial_logger.hpp"
#include "geometry/angles.hpp"
#include "geometry/units.hpp"
#include "robot/camera/aruco_tracker.hpp"
#include "robot/camera/eye_in_hand_camera.hpp"
#include "robot/camera/tactip_sensor.hpp"
#include "robot/mg400/mg400_robot.hpp"

namespace c2f::app {
namespace {

using geometry::deg_to_rad;
using geometry::m_to_mm;
using geometry::mm_to_m;
using geometry::rad_to_deg;
namespace mg = robot::mg400;
namespace cam = robot::camera;

/// Skill events and pushing samples to the database. On the real cell there is no ground
/// truth per sample: the sample's object pose is the skills' own estimate.
class Mg400Recorder final : public nodes::SkillEventSink {
 public:
  /// Where the rows go from now on (nullptr: nowhere).
  void set_logger(db::TrialLogger* logger) { logger_ = logger; }

  void on_skill_event(const nodes::SkillEventRecord& e) override {
    std::optional<db::SkillEvent> row = rows_.row(e);
    if (logger_ != nullptr && row) logger_->log_skill_event(*row);
  }

  void on_localisation(const nodes::LocalisationRecord& l) override {
    if (logger_ == nullptr) return;
    db::Localisation row = localisation_row(l);
    row.estimate_theta_deg = rad_to_deg(l.estimate.theta_rad);
    logger_->log_localisation(row);
  }

  void on_push_sample(const nodes::PushSampleRecord& s) override {
    ++pushes_;
    if (logger_ != nullptr) logger_->log_sample(sample_row(s, pose_mm(s.object_estimate)));
  }

  std::int64_t pushes() const { return pushes_; }

 private:
  db::TrialLogger* logger_ = nullptr;
  SkillEventRows rows_;
  std::int64_t pushes_ = 0;
};

cv::Rect parse_crop(const std::string& text) {
  cv::Rect r;
  char c1 = 0, c2 = 0, c3 = 0;
  std::istringstream in(text);
  if (!(in >> r.x >> c1 >> r.y >> c2 >> r.width >> c3 >> r.height) || c1 != ',' || c2 != ',' || c3 != ',' ||
      !(in >> std::ws).eof() || r.x < 0 || r.y < 0 || r.width <= 0 || r.height <= 0) {
    throw SimBadInput{fmt::format("--tactile-crop '{}': expected x,y,w,h in pixels (w, h > 0)", text)};
  }
  return r;
}

/// The ground-truth tracker, if configured: one marker pose per call, nullopt if not seen.
class GroundTruth {
 public:
  GroundTruth(const Mg400RunOptions& o) : marker_id_(o.marker_id) {
    if (o.tracker_camera.empty() != o.tracker_calibration.empty()) {
      throw SimBadInput{"--tracker-camera and --tracker-calibration go together"};
    }
    if (o.tracker_camera.empty()) return;
    try {
      tracker_.emplace(cam::load_camera_file(o.tracker_calibration, "T_table_camera"), cv::aruco::DICT_4X4_50);
      source_.emplace(o.tracker_camera);
    } catch (const std::exception& e) {
      throw SimBadInput{e.what()};
    }
    tracker_->set_default_top_height(mm_to_m(o.marker_top_mm));
  }
  bool enabled() const { return tracker_.has_value(); }
  std::optional<geometry::Pose2> pose() {
    if (!tracker_) return std::nullopt;
    const auto found = tracker_->detect(source_->read());
    const auto it = found.find(marker_id_);
    if (it == found.end()) return std::nullopt;
    return it->second.pose;
  }

 private:
  int marker_id_;
  std::optional<cam::ArucoTracker> tracker_;
  std::optional<cam::VideoSource> source_;
};

/// "MIN,MAX" in degrees, MIN < MAX.
std::pair<double, double> parse_wrist_range(const std::string& text) {
  double lo = 0, hi = 0;
  char comma = 0;
  std::istringstream in(text);
  if (!(in >> lo >> comma >> hi) || comma != ',' || !(in >> std::ws).eof() || !(lo < hi) || hi - lo > 720) {
    throw SimBadInput{
        fmt::format("--wrist-range '{}': expected MIN,MAX in degrees with MIN < MAX (at most 720 apart)", text)};
  }
  return {lo, hi};
}

void check_mg400_options(const Mg400RunOptions& o) {
  if (o.endpoint.host.empty()) throw SimBadInput{"--backend mg400 needs --ip ADDRESS"};
  if (!(o.max_speed_mm_s > 0) || !(o.full_speed_mm_s > 0)) {
    throw SimBadInput{"--max-speed-mm-s and --full-speed-mm-s must be > 0"};
  }
  if (!o.camera.empty() && o.calibration.empty()) throw SimBadInput{"--camera needs --calibration FILE"};
  if (std::isnan(o.table_z_mm)) {
    throw SimBadInput{
        "--backend mg400 needs --table-z-mm Z: the table surface's height in the robot base frame "
        "(measure it; the z limits are above the table, README 'Calibration')"};
  }
}

/// The eye-in-hand camera and the TacTip, when given; a bad file is bad input, reported before
/// anything moves.
struct Sensors {
  std::unique_ptr<cam::EyeInHandCamera> camera;
  std::unique_ptr<cam::TactipSensor> tactile;
};

Sensors open_sensors(const Mg400RunOptions& o) {
  Sensors s;
  try {
    if (!o.camera.empty()) s.camera = std::make_unique<cam::EyeInHandCamera>(o.camera, o.calibration);
    if (!o.tactile.empty()) {
      cam::TactipPreprocess pre;
      if (!o.tactile_crop.empty()) pre.crop_px = parse_crop(o.tactile_crop);
      pre.output_size_px = o.tactile_size_px;
      std::unique_ptr<cam::RealToSimModel> model;
      if (!o.tactile_model.empty()) model = std::make_unique<cam::RealToSimModel>(o.tactile_model);
      s.tactile = std::make_unique<cam::TactipSensor>(std::make_unique<cam::VideoSource>(o.tactile), pre,
                                                      std::move(model), robot::TactileCalibration{});
    }
  } catch (const cam::SensorError& e) {
    throw SimBadInput{e.what()};
  } catch (const cam::CalibrationError& e) {
    throw SimBadInput{e.what()};
  }
  return s;
}

mg::Mg400Config mg400_config(const Mg400RunOptions& o) {
  const auto [wrist_min_deg, wrist_max_deg] = parse_wrist_range(o.wrist_range);
  mg::Mg400Config config;
  config.endpoint = o.endpoint;
  config.table_z_in_base_m = mm_to_m(o.table_z_mm);
  config.limits.max_linear_speed_m_s = mm_to_m(o.max_speed_mm_s);
  config.full_scale_linear_speed_m_s = mm_to_m(o.full_speed_mm_s);
  config.speed_factor_percent = o.speed_factor > 0 ? std::optional<int>(o.speed_factor) : std::nullopt;
  config.accel_linear_percent = o.accel_percent;
  config.user_frame = o.user_frame;
  config.tool_frame = o.tool_frame;
  config.wrist_min_deg = wrist_min_deg;
  config.wrist_max_deg = wrist_max_deg;
  config.feedback_period = std::chrono::milliseconds(o.feedback_period_ms);
  config.clear_error_on_start = o.clear_error;
  return config;
}

/// The connected robot, its set-up on stderr; null (the reason on stderr) when it cannot connect.
std::unique_ptr<mg::Mg400Robot> connect(const Mg400RunOptions& o, const mg::Mg400Config& config, Sensors sensors) {
  std::unique_ptr<mg::Mg400Robot> robot;
  try {
    robot = std::make_unique<mg::Mg400Robot>(config, std::move(sensors.camera), std::move(sensors.tactile));
  } catch (const std::exception& e) {
    fmt::print(stderr, "MG400 at {}: {}\n", o.endpoint.host, e.what());
    return nullptr;
  }
  fmt::print(stderr, "MG400 at {}: SpeedFactor {} % ({}), User {} Tool {}, AccL {}, feedback every {} ms\n",
             o.endpoint.host, robot->speed_factor_percent(), o.speed_factor > 0 ? "sent" : "read from the controller",
             o.user_frame, o.tool_frame, o.accel_percent, robot->config().feedback_period.count());
  return robot;
}

/// Wall-clock pacing between ticks; the fault check runs every 2 ms while waiting, so a fault
/// halts the tree (and its skills stop the arm) within one tick period at most.
BetweenTicksHook paced_fault_watch(const mg::Mg400Robot& robot) {
  auto next_tick = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
  return [&robot, next_tick](double period_s) {
    *next_tick +=
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(period_s));
    do {
      if (std::string f = robot.fault(); !f.empty()) throw RobotStop{std::move(f)};
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    } while (std::chrono::steady_clock::now() < *next_tick);
  };
}

/// How the run on the arm ended.
struct Mg400Outcome {
  db::TrialStatus status = db::TrialStatus::kSuccess;
  std::string reason;
  bool faulted = false;  ///< the robot reported a fault
};

/// The outcome of `run`: a robot fault (with the controller's complete report, and the result
/// of --recover after an alarm) wins over an error while ticking, which wins over the tree's.
Mg400Outcome mg400_outcome(const SessionResult& run, mg::Mg400Robot& robot, const Mg400RunOptions& o,
                           const std::string& last_failure) {
  Mg400Outcome out;
  out.faulted = !run.stop_reason.empty();
  out.reason = out.faulted ? "fault: " + run.stop_reason : run.error;
  if (!robot.fault().empty()) {
    out.faulted = true;
    // The complete report: an alarm's ids arrive one GetErrorID() reply after the fault.
    out.reason = "fault: " + robot.fault_report(std::chrono::milliseconds(1500));
    if (o.recover && robot.fault_is_alarm()) {
      try {
        out.reason += "; " + robot.recover();
      } catch (const std::exception& e) {
        out.reason += fmt::format("; --recover: {}", e.what());
      }
    }
  }
  const ExecutionResult& result = run.execution;
  if (out.reason.empty() && result.status != bt::NodeStatus::kSuccess) {
    out.reason = result.hit_tick_limit ? fmt::format("still RUNNING after {} ticks", result.ticks) : last_failure;
    if (out.reason.empty()) out.reason = "the tree returned FAILURE";
  }
  out.status = trial_status(result, run.error, out.faulted ? out.reason : std::string());
  return out;
}

/// The trial row after it ran: the tracked final pose and its errors against `target`.
db::TrialResult mg400_result(const Mg400Outcome& outcome, const std::optional<geometry::Pose2>& final_pose,
                             const std::optional<geometry::Pose2>& target, double symmetry_deg) {
  db::TrialResult r;
  if (final_pose) {
    r.final_pose = pose_mm(*final_pose);
    if (target) {
      r.error_x_mm = m_to_mm(final_pose->x_m - target->x_m);
      r.error_y_mm = m_to_mm(final_pose->y_m - target->y_m);
      if (symmetry_deg > 0) {
        if (auto e =
                geometry::symmetric_angle_error(final_pose->theta_rad, target->theta_rad, deg_to_rad(symmetry_deg))) {
          r.error_theta_deg = rad_to_deg(*e);
        }
      }
    }
  }
  r.status = outcome.status;
  r.reason = outcome.reason;
  return r;
}

void print_mg400_report(const RunRequest& req, const Mg400RunOptions& o, const db::TrialResult& r,
                        const geometry::Pose4& ee, const std::optional<geometry::Pose2>& final_pose) {
  const bool success = r.status == db::TrialStatus::kSuccess;
  if (req.json) {
    nlohmann::ordered_json out;
    out["status"] = success ? "SUCCESS" : "FAILURE";
    out["trial_status"] = db::to_string(r.status);
    out["ticks"] = r.ticks;
    out["wall_time_s"] = r.wall_time_s;
    out["end_effector_mm_deg"] = {m_to_mm(ee.x_m), m_to_mm(ee.y_m), m_to_mm(ee.z_m), rad_to_deg(ee.r_rad)};
    out["final_pose"] = final_pose ? nlohmann::ordered_json({m_to_mm(final_pose->x_m), m_to_mm(final_pose->y_m),
                                                             rad_to_deg(final_pose->theta_rad)})
                                   : nlohmann::ordered_json(nullptr);
    out["reason"] = success ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r.reason);
    fmt::print("{}\n", out.dump());
    return;
  }
  fmt::print("{} after {} ticks ({:.2f} s wall){}\n", success ? "SUCCESS" : "FAILURE", r.ticks, r.wall_time_s,
             r.status == db::TrialStatus::kFault ? ": FAULT" : "");
  if (!success) fmt::print("reason: {}\n", r.reason);
  fmt::print("  end effector at ({:.1f}, {:.1f}, {:.1f}) mm, r {:.1f} deg\n", m_to_mm(ee.x_m), m_to_mm(ee.y_m),
             m_to_mm(ee.z_m), rad_to_deg(ee.r_rad));
  if (final_pose) {
    fmt::print("  object (marker {}) at ({:.1f}, {:.1f}) mm {:.1f} deg\n", o.marker_id, m_to_mm(final_pose->x_m),
               m_to_mm(final_pose->y_m), rad_to_deg(final_pose->theta_rad));
  }
}

}  // namespace

void add_mg400_options(CLI::App& cmd, Mg400RunOptions& o) {
  cmd.add_option("--ip", o.endpoint.host, "MG400 controller address (mg400 backend)")->capture_default_str();
  cmd.add_option("--dashboard-port", o.endpoint.dashboard_port, "MG400 dashboard port (mg400)")
      ->capture_default_str()
      ->check(CLI::Range(1, 65535));
  cmd.add_option("--motion-port", o.endpoint.motion_port, "MG400 motion port (mg400)")
      ->capture_default_str()
      ->check(CLI::Range(1, 65535));
  cmd.add_option("--feedback-port", o.endpoint.feedback_port, "MG400 feedback port (mg400)")
      ->capture_default_str()
      ->check(CLI::Range(1, 65535));
  cmd.add_option("--camera", o.camera, "Eye-in-hand camera: index, device or video file (mg400)");
  cmd.add_option("--calibration", o.calibration, "Eye-in-hand camera calibration, OpenCV YAML (mg400)");
  cmd.add_option("--tactile", o.tactile, "TacTip camera: index, device or video file (mg400)");
  cmd.add_option("--tactile-model", o.tactile_model, "Real-to-sim tactile model for OpenCV dnn (mg400)");
  cmd.add_option("--tactile-crop", o.tactile_crop, "TacTip crop x,y,w,h in pixels (mg400)");
  cmd.add_option("--tactile-size", o.tactile_size_px, "TacTip model input size in pixels (mg400)")
      ->capture_default_str()
      ->check(CLI::Range(8, 1024));
  cmd.add_option("--tracker-camera", o.tracker_camera, "Fixed ArUco ground-truth camera (mg400)");
  cmd.add_option("--tracker-calibration", o.tracker_calibration, "Its calibration with T_table_camera (mg400)");
  cmd.add_option("--marker-id", o.marker_id, "ArUco id (DICT_4X4_50) on the object's top (mg400)")
      ->capture_default_str();
  cmd.add_option("--marker-top-mm", o.marker_top_mm, "Height of the marker above the table (mg400)")
      ->capture_default_str();
  cmd.add_option("--symmetry-deg", o.symmetry_deg, "Object symmetry for the angle error, 0 = none (mg400)")
      ->capture_default_str();
  cmd.add_option("--table-z-mm", o.table_z_mm, "Table surface height in the robot base frame (mg400)")
      ->capture_default_str();
  cmd.add_option("--max-speed-mm-s", o.max_speed_mm_s, "Linear speed limit (mg400)")->capture_default_str();
  cmd.add_option("--full-speed-mm-s", o.full_speed_mm_s, "Measured linear speed at SpeedL=100 (mg400)")
      ->capture_default_str();
  cmd.add_option("--speed-factor", o.speed_factor,
                 "Global SpeedFactor 1..100 sent at start; 0 reads it from the controller (mg400)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100));
  cmd.add_option("--accel-percent", o.accel_percent, "AccL: linear acceleration ratio 1..100 (mg400)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  cmd.add_option("--user", o.user_frame, "User frame selected at start, 0..9 (mg400)")
      ->capture_default_str()
      ->check(CLI::Range(0, 9));
  cmd.add_option("--tool", o.tool_frame, "Tool frame selected at start, 0..9 (mg400)")
      ->capture_default_str()
      ->check(CLI::Range(0, 9));
  cmd.add_option("--wrist-range", o.wrist_range, "MIN,MAX of the tool's r the cable allows, deg (mg400)")
      ->capture_default_str();
  cmd.add_option("--feedback-period-ms", o.feedback_period_ms,
                 "Feedback packet period; 0: from the port, 30004 8, 30005 200, 30006 50 (mg400)")
      ->capture_default_str()
      ->check(CLI::Range(0, 10000));
  cmd.add_flag("--clear-error", o.clear_error, "ClearError + Continue at start, confirmed by the feedback (mg400)");
  cmd.add_flag("--recover", o.recover, "After an alarm during the task: ClearError + Continue, confirmed (mg400)");
}

int run_mg400(const RunRequest& req, const Mg400RunOptions& o, const SimRunOptions& dbo) {
  const auto wall_start = std::chrono::steady_clock::now();
  check_mg400_options(o);
  const mg::Mg400Config config = mg400_config(o);
  Sensors sensors = open_sensors(o);
  GroundTruth truth(o);
  const std::unique_ptr<mg::Mg400Robot> robot = connect(o, config, std::move(sensors));
  if (!robot) return kExitTaskFailed;

  Mg400Recorder recorder;
  nodes::SkillWorkspace workspace;
  workspace.radius_min_m = config.limits.radius_min_m;
  workspace.radius_max_m = config.limits.radius_max_m;
  TrialSession session(*robot, workspace, &recorder, find_data_file("models"));
  session.set_tree(load_run_tree(session.factory(), req.tree_file));
  bt::Tree& tree = session.tree();
  write_blackboard(tree, req.sets, "--set");

  // The tree and its entries are valid: only now is the database opened and the run row written.
  const std::unique_ptr<RunLog> log = open_run_log(dbo, run_info(req, "mg400"));
  db::TrialLogger* logger = log ? &log->logger() : nullptr;
  recorder.set_logger(logger);
  const std::optional<geometry::Pose2> target = object_target(*tree.root_blackboard(), "");
  observe_run(tree, logger, req);
  if (logger) {
    db::TrialInfo info;
    info.method = dbo.method;
    info.object = "real";
    if (auto p = truth.pose()) info.initial = pose_mm(*p);
    if (target) info.target = pose_mm(*target);
    logger->begin_trial(info);
  }
  const SessionResult run = session.run(run_executor_options(req), paced_fault_watch(*robot), req.tree_file,
                                        &req.monitor);  // --groot
  const Mg400Outcome outcome = mg400_outcome(run, *robot, o, session.context().last_failure);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const geometry::Pose4 ee = robot->end_effector_pose();
  std::optional<geometry::Pose2> final_pose;
  try {
    final_pose = truth.pose();
  } catch (const std::exception& e) {
    fmt::print(stderr, "warning: ground-truth camera: {}\n", e.what());
  }
  robot->shutdown();

  db::TrialResult r = mg400_result(outcome, final_pose, target, o.symmetry_deg);
  r.sim_time_s = session.clock()->now_s();
  r.wall_time_s = wall_s;
  r.ticks = run.execution.ticks;
  r.pushes = recorder.pushes();
  if (log) log->finish(r, outcome.status == db::TrialStatus::kSuccess);
  print_mg400_report(req, o, r, ee, final_pose);
  if (logger && !req.json) fmt::print("logged to {} (run {})\n", dbo.db_file, logger->run_id());
  return outcome.status == db::TrialStatus::kSuccess ? kExitSuccess : kExitTaskFailed;
}

}  // namespace c2f::app
