#pragma once
// The simulated work cell behind the Robot interface: an ODE World, the kinematic Arm, the
// eye-in-hand camera and the tactile sensor. Skills see only the Robot interface; the harness
// steps time (advance) and may read ground truth through world().
#include <memory>
#include <random>

#include "robot/robot.hpp"
#include "sim/arm.hpp"
#include "sim/camera_renderer.hpp"
#include "sim/physics_monitor.hpp"
#include "sim/scene.hpp"
#include "sim/tactile_renderer.hpp"
#include "sim/world.hpp"

namespace c2f::sim {

class SimRobot final : public robot::Robot {
 public:
  /// Samples the scene's objects with `seed` (initial poses, randomisation) and starts at the
  /// arm's home pose.
  SimRobot(Scene scene, std::uint64_t seed);
  /// Uses the given objects as they are.
  SimRobot(Scene scene, const std::vector<PlacedObject>& objects, std::uint64_t seed);

  // robot::Robot
  robot::CommandResult move_linear(const geometry::Pose4& target, double speed_m_s) override;
  robot::CommandResult move_velocity(const robot::Twist4& twist) override;
  void stop() override;
  bool is_moving() const override;
  geometry::Pose4 end_effector_pose() const override;
  cv::Mat camera_image() override;
  robot::CameraCalibration camera_calibration() const override;
  cv::Mat tactile_image() override;
  robot::TactileCalibration tactile_calibration() const override;
  double now_s() const override;
  /// A physics failure (NaN, object off the table, deep interpenetration, the end effector in a
  /// wall), or the arm stopping at the workspace boundary in velocity mode (until the next
  /// command).
  std::string fault() const override;

  // Simulation control and ground truth (harness, tests, metrics: not for skills).
  /// One physics step; the arm's profile drives the kinematic end effector. No-op after a fault.
  void step();
  /// Steps until now_s() has advanced by `duration_s` (rounded to whole steps).
  void advance(double duration_s);
  /// Steps until the arm stops moving or `timeout_s` passes; true if it stopped.
  bool wait_until_still(double timeout_s);
  /// Teleports the end effector (refused outside the workspace).
  robot::CommandResult reset_end_effector(const geometry::Pose4& pose);

  World& world() { return *world_; }
  const World& world() const { return *world_; }
  const Scene& scene() const { return scene_; }
  const Arm& arm() const { return arm_; }
  /// The tactile depth map (metres) without noise, ground truth for tests.
  cv::Mat tactile_depth_m() const;

 private:
  Scene scene_;
  std::unique_ptr<World> world_;
  Arm arm_;
  CameraRenderer camera_renderer_;
  std::mt19937_64 tactile_rng_;
  std::string fault_;
};

}  // namespace c2f::sim
