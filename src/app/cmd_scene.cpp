// `c2f scene SCENE.xml`: renders the simulated cell (overview, eye-in-hand camera, tactile
// sensor) and, with --push "x;y;heading_deg;distance_mm", runs an open-loop straight push for
// checking the physics by hand. Bad scenes exit 2 with file:line; a physics fault exits 1.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>

#include "app/registry.hpp"
#include "app/sim_backend.hpp"
#include "geometry/units.hpp"
#include "sim/input_error.hpp"
#include "sim/open_loop_push.hpp"
#include "sim/overview_renderer.hpp"
#include "sim/sim_robot.hpp"
#include "sim/xml_fields.hpp"

namespace c2f::app {
namespace {

using geometry::deg_to_rad;
using geometry::m_to_mm;
using geometry::mm_to_m;
using geometry::rad_to_deg;

struct SceneOptions {
  std::string scene_file;
  std::optional<std::uint64_t> seed;
  std::string object, initial, overview, camera, tactile, push, look;
  double speed_mm_s = 20;
  bool json = false;
  std::string realism;  ///< --realism; empty: the scene's profile
};

void write_png(const std::string& path, const cv::Mat& image) {
  if (!cv::imwrite(path, image)) throw std::runtime_error(fmt::format("{}: cannot write the image", path));
}

/// Moves the dome into the first object from the robot's side (along +x) until the indentation
/// reaches 2 mm, the object starts to slide (moved 1 mm) or 60 mm have been travelled, so the
/// tactile picture shows a contact.
void probe_first_object(sim::SimRobot& robot) {
  const geometry::Pose2 p = robot.world().object_pose(0);
  const geometry::Pose2 before = p;
  const double R = robot.scene().tactile.dome_radius_m;
  const double start_x = p.x_m - robot.world().object_spec(0).bounding_radius_m() - R - 0.005;
  if (!robot.reset_end_effector(sim::flange_for_dome(robot.scene(), start_x, p.y_m, 0.0))) return;
  if (!robot.move_linear(sim::flange_for_dome(robot.scene(), start_x + 0.06, p.y_m, 0.0), 0.01)) return;
  while (robot.is_moving() && robot.fault().empty()) {
    robot.advance(0.01);
    double deepest = 0;
    cv::minMaxLoc(robot.tactile_depth_m(), nullptr, &deepest);
    const geometry::Pose2 now = robot.world().object_pose(0);
    if (deepest >= 0.002 || std::hypot(now.x_m - before.x_m, now.y_m - before.y_m) > 0.001) break;
  }
  robot.stop();
  robot.wait_until_still(1.0);
}

/// Bad input found after the scene loaded: printed as "c2f scene: <message>", exit code 2.
struct SceneBadInput {
  std::string message;
};

/// --push "x_mm;y_mm;heading_deg;distance_mm" at --speed; nullopt without --push.
std::optional<sim::StraightPush> parse_push(const SceneOptions& o) {
  if (o.push.empty()) return std::nullopt;
  const auto v = sim::parse_tuple(o.push);
  if (!v || v->size() != 4 || (*v)[3] <= 0) {
    throw SceneBadInput{
        fmt::format("--push: expected \"x_mm;y_mm;heading_deg;distance_mm\" with distance > 0, got '{}'", o.push)};
  }
  if (!(o.speed_mm_s > 0)) throw SceneBadInput{"--speed: must be > 0 mm/s"};
  return sim::StraightPush{mm_to_m((*v)[0]), mm_to_m((*v)[1]),      deg_to_rad((*v)[2]),
                           mm_to_m((*v)[3]), mm_to_m(o.speed_mm_s), 1.0};
}

/// --look "x_mm;y_mm;z_mm;r_deg"; nullopt without it.
std::optional<geometry::Pose4> parse_look(const SceneOptions& o) {
  if (o.look.empty()) return std::nullopt;
  const auto v = sim::parse_tuple(o.look);
  if (!v || v->size() != 4) {
    throw SceneBadInput{fmt::format("--look: expected \"x_mm;y_mm;z_mm;r_deg\", got '{}'", o.look)};
  }
  return geometry::Pose4{mm_to_m((*v)[0]), mm_to_m((*v)[1]), mm_to_m((*v)[2]), deg_to_rad((*v)[3])};
}

/// --camera: the eye-in-hand picture from --look, or from the home height straight above the
/// first object; the arm goes home after.
void write_camera(sim::SimRobot& robot, const sim::Scene& scene, const SceneOptions& o,
                  const std::optional<geometry::Pose4>& look, const std::string& realism) {
  const geometry::Pose2 first = robot.world().object_pose(0);
  const geometry::Pose4 from = look.value_or(geometry::Pose4{first.x_m, first.y_m, scene.arm.home.z_m, 0.0});
  if (auto r = robot.reset_end_effector(from); !r) throw SceneBadInput{"camera pose refused: " + r.reason};
  cv::Mat camera = robot.camera_image();
  sim::draw_caption(camera, "realism: " + realism);
  write_png(o.camera, camera);
  robot.reset_end_effector(scene.arm.home);
}

/// Runs the open-loop push; returns the dome's and the object's paths for the overview.
std::vector<sim::Overlay> run_push(sim::SimRobot& robot, const sim::Scene& scene, const sim::StraightPush& push) {
  sim::Overlay dome{{}, cv::Scalar(0, 140, 255), 2, false, "sensor dome path"};
  sim::Overlay object{{}, cv::Scalar(200, 60, 0), 2, false, "object path"};
  const double step = 0.005;  // trajectory sample spacing along the push (m)
  const geometry::Pose4 start = sim::flange_for_dome(scene, push.x_m, push.y_m, push.heading_rad);
  if (auto r = robot.reset_end_effector(start); !r) throw SceneBadInput{"--push start refused: " + r.reason};
  const geometry::Pose4 end =
      sim::flange_for_dome(scene, push.x_m + push.distance_m * std::cos(push.heading_rad),
                           push.y_m + push.distance_m * std::sin(push.heading_rad), push.heading_rad);
  if (auto r = robot.move_linear(end, push.speed_m_s); !r) throw SceneBadInput{"--push refused: " + r.reason};
  double next_sample = 0;
  while (robot.is_moving() && robot.fault().empty()) {
    robot.step();
    const Eigen::Vector3d s = robot.world().X_TableSensor().translation();
    if (robot.now_s() >= next_sample) {
      dome.points_m.emplace_back(s.x(), s.y());
      object.points_m.push_back(robot.world().object_pose(0).position());
      next_sample = robot.now_s() + step / push.speed_m_s;
    }
  }
  robot.advance(push.settle_s);
  object.points_m.push_back(robot.world().object_pose(0).position());
  return {dome, object};
}

/// The objects' poses, as JSON (--json) or one line each.
void print_scene_report(const sim::SimRobot& robot, const sim::Scene& scene, const SceneOptions& o, std::uint64_t seed,
                        const std::string& realism, bool pushed, double wall_s) {
  if (o.json) {
    nlohmann::json j;
    j["objects"] = nlohmann::json::array();
    for (std::size_t i = 0; i < robot.world().object_count(); ++i) {
      const geometry::Pose2 p = robot.world().object_pose(i);
      j["objects"].push_back({{"name", robot.world().object_name(i)},
                              {"x_mm", m_to_mm(p.x_m)},
                              {"y_mm", m_to_mm(p.y_m)},
                              {"theta_deg", rad_to_deg(p.theta_rad)}});
    }
    j["sim_time_s"] = robot.now_s();
    j["wall_time_s"] = wall_s;
    j["realism"] = realism;
    if (!robot.fault().empty()) j["fault"] = robot.fault();
    fmt::print("{}\n", j.dump(2));
    return;
  }
  fmt::print("scene '{}' (seed {}, realism {}): {} object(s), {} wall(s)\n", scene.name, seed, realism,
             robot.world().object_count(), scene.walls.size());
  for (std::size_t i = 0; i < robot.world().object_count(); ++i) {
    const geometry::Pose2 p = robot.world().object_pose(i);
    fmt::print("  {:<12} {:<14} x {:7.1f} mm  y {:7.1f} mm  theta {:7.2f} deg\n", robot.world().object_name(i),
               sim::shape_name(robot.world().object_spec(i).shape), m_to_mm(p.x_m), m_to_mm(p.y_m),
               rad_to_deg(p.theta_rad));
  }
  if (pushed) fmt::print("push: {:.3f} s simulated in {:.3f} s wall\n", robot.now_s(), wall_s);
}

int run_scene(const SceneOptions& o) {
  sim::Scene scene;
  try {
    scene = sim::load_scene(o.scene_file);
    if (!o.object.empty()) sim::set_object_type(scene, 0, o.object);
    if (!o.initial.empty()) sim::set_object_at_initial_pose(scene, 0, o.initial);
    if (!o.realism.empty()) sim::set_realism_profile(scene, o.realism);
  } catch (const sim::InputError& e) {
    fmt::print(stderr, "c2f scene: {}\n", e.what());
    return kExitBadInput;
  }
  try {
    const std::optional<sim::StraightPush> push = parse_push(o);
    const std::optional<geometry::Pose4> look = parse_look(o);
    const std::uint64_t seed = o.seed.value_or(scene.seed);
    const std::string realism = sim::realism_label(scene.realism);
    sim::SimRobot robot(scene, seed);
    const auto wall_start = std::chrono::steady_clock::now();
    if (!o.camera.empty()) write_camera(robot, scene, o, look, realism);
    const std::vector<sim::Overlay> overlays = push ? run_push(robot, scene, *push) : std::vector<sim::Overlay>{};
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    if (!o.overview.empty()) {
      std::vector<sim::PoseMarker> markers;
      if (scene.objects.size() == 1)
        for (const auto& t : scene.targets) {
          markers.push_back({robot.world().object_spec(0), t.pose, sim::kTargetColour, t.name + " target"});
        }
      const sim::OverviewCaption caption{
          fmt::format("scene '{}' ({}), seed {}, realism {}", scene.name, o.scene_file, seed, realism),
          push ? fmt::format("after an open-loop push of {:.0f} mm: {:.2f} s simulated{}", m_to_mm(push->distance_m),
                             robot.now_s(), robot.fault().empty() ? "" : "; fault: " + robot.fault())
               : std::string("as loaded, before any motion")};
      write_png(o.overview, sim::render_overview(robot.world().snapshot(), overlays, markers, caption));
    }
    print_scene_report(robot, scene, o, seed, realism, push.has_value(), wall_s);
    // Last: the tactile picture may press on (and move) the first object.
    if (!o.tactile.empty()) {
      if (!push) probe_first_object(robot);
      cv::Mat t = robot.tactile_image(), big;
      cv::resize(t, big, cv::Size(256, 256), 0, 0, cv::INTER_NEAREST);
      sim::draw_caption(big, "realism: " + realism);
      write_png(o.tactile, big);
    }
    if (!robot.fault().empty()) {
      fmt::print(stderr, "c2f scene: physics fault: {}\n", robot.fault());
      return kExitTaskFailed;
    }
  } catch (const SceneBadInput& e) {
    fmt::print(stderr, "c2f scene: {}\n", e.message);
    return kExitBadInput;
  }
  return kExitSuccess;
}

}  // namespace

void add_scene_command(CLI::App& app, CommandContext& context) {
  auto o = std::make_shared<SceneOptions>();
  CLI::App* cmd = app.add_subcommand("scene", "Render a simulated scene, or run an open-loop straight push in it");
  cmd->add_option("scene", o->scene_file, "Scene XML (sim/scenes/*.xml)")->required();
  cmd->add_option("--seed", o->seed, "Seed for the scene's random ranges and noise (default: the scene's)")
      ->check(seed_range());
  cmd->add_option("--object", o->object, "Replace the first object's type (a catalogue name)");
  cmd->add_option("--initial", o->initial, "Put the first object at a named <InitialPose>");
  cmd->add_option("--overview", o->overview, "Write the top view (PNG), after the push if any")->check(picture_path());
  cmd->add_option("--camera", o->camera, "Write the eye-in-hand camera image (PNG)");
  cmd->add_option("--look", o->look, "Camera flange pose \"x;y;z;r\" (mm, deg); default above the first object");
  cmd->add_option("--tactile", o->tactile, "Write the tactile image (PNG, shown 256x256), pressed on the first object");
  cmd->add_option("--push", o->push,
                  "Straight push \"x;y;heading_deg;distance_mm\": dome centre start (mm, table frame)");
  cmd->add_option("--speed", o->speed_mm_s, "Push speed in mm/s (default 20)");
  cmd->add_flag("--json", o->json, "Print final object poses and timings as JSON");
  cmd->add_option("--realism", o->realism, "Simulator error model: ideal | realistic (default: the scene's <Realism>)")
      ->check(CLI::IsMember({"ideal", "realistic"}));
  cmd->callback([o, &context] { context.exit_code = run_scene(*o); });
}

}  // namespace c2f::app
