#include "sim/sim_robot.hpp"

#include <cmath>

namespace c2f::sim {

SimRobot::SimRobot(Scene scene, std::uint64_t seed)
    : SimRobot(scene, sample_objects(scene, seed), seed) {}

SimRobot::SimRobot(Scene scene, const std::vector<PlacedObject>& objects, std::uint64_t seed)
    : scene_(std::move(scene)),
      world_(std::make_unique<World>(scene_, objects)),
      arm_(scene_.arm, scene_.arm.home),
      camera_renderer_({scene_.camera.noise_sigma, scene_.camera.lighting_variation}, seed ^ 0x9e3779b97f4a7c15ULL),
      tactile_rng_(seed ^ 0xc2b2ae3d27d4eb4fULL) {
  world_->set_end_effector_motion(arm_.pose(), arm_.pose());
}

robot::CommandResult SimRobot::move_linear(const geometry::Pose4& target, double speed_m_s) {
  return arm_.move_linear(target, speed_m_s, now_s());
}

robot::CommandResult SimRobot::move_velocity(const robot::Twist4& twist) { return arm_.move_velocity(twist, now_s()); }

void SimRobot::stop() { arm_.stop(now_s()); }

bool SimRobot::is_moving() const { return arm_.is_moving(); }

geometry::Pose4 SimRobot::end_effector_pose() const { return arm_.pose(); }

double SimRobot::now_s() const { return world_->time_s(); }

std::string SimRobot::fault() const { return fault_.empty() ? arm_.last_fault() : fault_; }

robot::CameraCalibration SimRobot::camera_calibration() const {
  robot::CameraCalibration c;
  c.intrinsics = geometry::PinholeIntrinsics::from_fov(scene_.camera.width_px, scene_.camera.height_px, scene_.camera.fov_rad);
  c.X_FlangeCamera = geometry::downward_camera_mount(scene_.camera.p_FlangeCamera_m);
  return c;
}

robot::TactileCalibration SimRobot::tactile_calibration() const {
  robot::TactileCalibration c;
  c.p_FlangeDomeCentre_m = scene_.tactile.p_FlangeDomeCentre_m;
  c.dome_radius_m = scene_.tactile.dome_radius_m;
  c.depth_full_scale_m = scene_.tactile.depth_full_scale_m;
  return c;
}

cv::Mat SimRobot::camera_image() {
  const robot::CameraCalibration cal = camera_calibration();
  const Eigen::Isometry3d X_TC = geometry::to_isometry(arm_.pose()) * cal.X_FlangeCamera;
  return camera_renderer_.render(world_->snapshot(), cal.intrinsics, X_TC);
}

namespace {
TactileRenderOptions tactile_options(const TactileSpec& t) {
  return {t.resolution_px, t.dome_radius_m, t.depth_full_scale_m, t.noise_sigma_m};
}
}  // namespace

cv::Mat SimRobot::tactile_image() {
  return render_tactile(world_->snapshot(), world_->X_TableSensor(), tactile_options(scene_.tactile), tactile_rng_);
}

cv::Mat SimRobot::tactile_depth_m() const {
  return tactile_depth_map(world_->snapshot(), world_->X_TableSensor(), tactile_options(scene_.tactile));
}

void SimRobot::step() {
  if (!fault_.empty()) return;  // a physics failure freezes the simulation
  const geometry::Pose4 now = arm_.pose();
  arm_.update(world_->time_s() + world_->step_s());
  world_->set_end_effector_motion(now, arm_.pose());
  world_->step();
  fault_ = check_physics(*world_);
}

void SimRobot::advance(double duration_s) {
  const auto n = static_cast<long>(std::llround(duration_s / world_->step_s()));
  for (long i = 0; i < n && fault_.empty(); ++i) step();
}

bool SimRobot::wait_until_still(double timeout_s) {
  const double end = now_s() + timeout_s;
  while (arm_.is_moving() && now_s() < end && fault_.empty()) step();
  return !arm_.is_moving();
}

robot::CommandResult SimRobot::reset_end_effector(const geometry::Pose4& pose) {
  auto r = arm_.reset(pose, now_s());
  if (r) world_->set_end_effector_motion(pose, pose);
  return r;
}

}  // namespace c2f::sim
