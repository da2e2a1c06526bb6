#include <gtest/gtest.h>

#include <cmath>

#include "geometry/angles.hpp"
#include "geometry/units.hpp"
#include "sim/open_loop_push.hpp"
#include "test_paths.hpp"

namespace c2f::sim {
namespace {

using test::source_path;

Scene single(const std::string& type = "cuboid") {
  Scene s = load_scene(source_path("sim/scenes/push_single.xml"));
  set_object_type(s, 0, type);
  s.randomisation = {};                            // exact mass and friction from the catalogue
  set_realism_profile(s, RealismProfile::kIdeal);  // the physics itself, without the error model
  return s;
}

/// Pushes the object at (270, 0) mm along +x with the dome `offset_m` to its left, 100 mm of
/// pushing after first contact; returns the yaw change (radians).
double push_yaw(double offset_m, const std::string& type = "cuboid") {
  SimRobot robot(single(type), 1);
  // The face toward -x: a box's half size, a regular prism's apothem (flat face toward +x and -x
  // for an even number of sides).
  const ObjectSpec& spec = robot.world().object_spec(0);
  const double half =
      spec.shape == ShapeKind::kBox ? spec.size_x_m / 2 : spec.radius_m * std::cos(geometry::kPi / spec.sides);
  const double R = robot.scene().tactile.dome_radius_m;
  const double contact_x = 0.270 - half - R;
  StraightPush push{contact_x - 0.005, offset_m, 0.0, 0.105, 0.05, 0.3};
  const PushOutcome out = run_straight_push(robot, push);
  EXPECT_TRUE(out.ok) << out.reason;
  return geometry::wrap_angle(robot.world().object_pose(0).theta_rad);
}

TEST(Physics, OffCentrePushTurnsTheBox) {
  const double yaw_left = push_yaw(0.010);
  const double yaw_right = push_yaw(-0.010);
  EXPECT_GT(std::abs(yaw_left), geometry::deg_to_rad(5)) << yaw_left;
  // Pushing left of the centre line turns the box clockwise, and the other way round.
  EXPECT_LT(yaw_left, 0);
  EXPECT_GT(yaw_right, 0);
}

TEST(Physics, CentredPushDoesNotTurnTheBox) { EXPECT_LT(std::abs(push_yaw(0.0)), geometry::deg_to_rad(0.5)); }

TEST(Physics, PrismsOnTheirSupportVerticesTurnLikeTheBox) {
  // The hexagon and octagon rest on alternate bottom vertices (flat_support.hpp): pushed off
  // centre they turn the way the box does, pushed through the centre they do not.
  for (const char* type : {"hexagon", "octagon"}) {
    const double yaw_left = push_yaw(0.010, type), yaw_right = push_yaw(-0.010, type),
                 yaw_centred = push_yaw(0.0, type);
    EXPECT_LT(yaw_left, -geometry::deg_to_rad(5)) << type;
    EXPECT_GT(yaw_right, geometry::deg_to_rad(5)) << type;
    EXPECT_LT(std::abs(yaw_centred), geometry::deg_to_rad(0.5)) << type;
  }
}

TEST(Physics, ObjectAtRestStaysPut) {
  for (const char* type : {"cuboid", "hexagon", "octagon", "glass_jar", "apple"}) {
    SimRobot robot(single(type), 1);
    robot.advance(0.2);  // let contacts settle
    const geometry::Pose2 before = robot.world().object_pose(0);
    robot.advance(10.0);
    const geometry::Pose2 after = robot.world().object_pose(0);
    EXPECT_TRUE(robot.fault().empty()) << robot.fault();
    EXPECT_LT(std::hypot(after.x_m - before.x_m, after.y_m - before.y_m), 1e-4) << type;
  }
}

TEST(Physics, FlatRestingPrismsUseTheirSupportVertices) {
  // Table contact joints of an object resting flat (awake, before it falls asleep): the
  // hexagon's and octagon's alternate bottom vertices, every corner of the others.
  for (const auto& [type, contacts] :
       std::vector<std::pair<const char*, int>>{{"hexagon", 3}, {"octagon", 4}, {"cuboid", 4}, {"wedge", 4}}) {
    SimRobot robot(single(type), 1);
    robot.advance(0.05);
    EXPECT_EQ(robot.world().contact_stats().object_contacts, contacts) << type;
  }
}

double mean_push_force(double mass_scale, double friction_scale) {
  Scene s = single();
  s.randomisation.mass_scale = {mass_scale, mass_scale};
  s.randomisation.friction_scale = {friction_scale, friction_scale};
  SimRobot robot(s, 1);
  const PushOutcome out = run_straight_push(robot, {0.215, 0.0, 0.0, 0.06, 0.03, 0.1});
  EXPECT_TRUE(out.ok) << out.reason;
  return out.mean_force_n;
}

TEST(Physics, HeavierOrHigherFrictionNeedsMoreForce) {
  const double base = mean_push_force(1.0, 1.0);
  EXPECT_GT(base, 0.1);
  EXPECT_GT(mean_push_force(2.0, 1.0), 1.5 * base);
  EXPECT_GT(mean_push_force(1.0, 2.0), 1.2 * base);
}

TEST(Physics, SameSceneAndSeedGiveIdenticalPoses) {
  const Scene s = load_scene(source_path("sim/scenes/box_packing.xml"));
  auto run = [&](std::uint64_t seed) {
    SimRobot robot(s, seed);
    const geometry::Pose2 hex = robot.world().object_pose(1);
    StraightPush push{hex.x_m - 0.08, hex.y_m + 0.004, 0.0, 0.12, 0.05, 0.0};
    run_straight_push(robot, push);
    robot.advance(10.0 - robot.now_s());
    std::vector<geometry::Pose2> poses;
    for (std::size_t i = 0; i < robot.world().object_count(); ++i) poses.push_back(robot.world().object_pose(i));
    return poses;
  };
  const auto a = run(5), b = run(5), c = run(6);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x_m, b[i].x_m);  // bit for bit
    EXPECT_EQ(a[i].y_m, b[i].y_m);
    EXPECT_EQ(a[i].theta_rad, b[i].theta_rad);
  }
  EXPECT_NE(a[0].x_m, c[0].x_m);
}

TEST(PhysicsMonitor, ReportsAnObjectOffTheTable) {
  SimRobot robot(single(), 1);
  EXPECT_EQ(check_physics(robot.world()), "");
  robot.world().set_object_pose(0, {0.9, 0.0, 0.0});
  const std::string why = check_physics(robot.world());
  EXPECT_NE(why.find("'cuboid' left the table"), std::string::npos) << why;
  robot.step();
  EXPECT_FALSE(robot.fault().empty());
  const double t = robot.now_s();
  robot.advance(1.0);  // a faulted simulation stops stepping, it does not crash
  EXPECT_EQ(robot.now_s(), t);
}

TEST(PhysicsMonitor, ChecksASleepingObjectAgainOnceMoved) {
  SimRobot robot(single(), 1);
  robot.advance(1.0);  // the object settles and falls asleep
  ASSERT_TRUE(robot.world().object_unchanged_by_last_step(0));
  EXPECT_EQ(check_physics(robot.world()), "");
  robot.world().set_object_pose(0, {0.9, 0.0, 0.0});  // teleported while asleep
  EXPECT_FALSE(robot.world().object_unchanged_by_last_step(0));
  EXPECT_NE(check_physics(robot.world()).find("'cuboid' left the table"), std::string::npos);
}

TEST(PhysicsMonitor, ReportsNonFiniteState) {
  SimRobot robot(single(), 1);
  robot.world().set_object_pose(0, {std::nan(""), 0.0, 0.0});
  EXPECT_NE(check_physics(robot.world()).find("non-finite"), std::string::npos);
}

TEST(PhysicsMonitor, ReportsTheDomeCrushingAnObject) {
  // Push the box into a wall: the kinematic dome cannot stop, so it penetrates deeply.
  Scene s = single();
  s.walls.push_back({"w", {0.30, 0.0, geometry::deg_to_rad(90)}, 0.2, 0.01, 0.05});
  SimRobot robot(s, 1);
  const PushOutcome out = run_straight_push(robot, {0.215, 0.0, 0.0, 0.08, 0.05, 0.0});
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.reason.find("tactile dome is pressed"), std::string::npos) << out.reason;
}

TEST(PhysicsMonitor, ReportsTheEndEffectorInAWall) {
  Scene s = single();
  s.walls.push_back({"w", {0.24, 0.10, 0.0}, 0.1, 0.01, 0.05});
  SimRobot robot(s, 1);
  const PushOutcome out = run_straight_push(robot, {0.215, 0.06, geometry::deg_to_rad(90), 0.06, 0.05, 0.0});
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.reason.find("hit a wall"), std::string::npos) << out.reason;
}

}  // namespace
}  // namespace c2f::sim
