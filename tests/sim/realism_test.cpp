// The realism model (sim/realism.hpp): parsing, per-trial draws, the ideal profile reproducing the
// idealised simulator bit for bit, and each error source's effect on its own.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "geometry/units.hpp"
#include "sim/camera_renderer.hpp"
#include "sim/open_loop_push.hpp"
#include "sim/sim_robot.hpp"
#include "sim/tactile_renderer.hpp"
#include "test_paths.hpp"

namespace c2f::sim {
namespace {

using test::source_path;
using test::write_temp;

/// push_single.xml under `profile`, with some sources set explicitly (XML names and units).
Scene scene_with(RealismProfile profile, std::vector<std::pair<std::string, double>> overrides = {}) {
  Scene s = load_scene(source_path("sim/scenes/push_single.xml"));
  s.realism_overrides = std::move(overrides);
  set_realism_profile(s, profile);
  return s;
}

/// A position-weighted checksum of an 8-bit image (the values below were recorded with it).
double checksum(const cv::Mat& m) {
  double s = 0;
  int k = 0;
  for (int r = 0; r < m.rows; ++r) {
    const uchar* p = m.ptr<uchar>(r);
    for (int c = 0; c < m.cols * m.channels(); ++c) s += double(p[c]) * double((++k) % 97 + 1);
  }
  return s;
}

/// Pushes the (seed 7) cuboid 8 mm off its centre line: a tactile image after 12 mm, then 60 mm more.
struct PushRecord {
  double camera = 0, tactile = 0, camera_after = 0;
  geometry::Pose2 pose;
  geometry::Pose4 ee;
  double time_s = 0;
  std::string fault;
};
PushRecord record_push(const Scene& scene) {
  SimRobot robot(scene, 7);
  PushRecord r;
  r.camera = checksum(robot.camera_image());
  const geometry::Pose4 start = flange_for_dome(robot.scene(), 0.215, 0.008, 0.0);
  EXPECT_TRUE(robot.reset_end_effector(start));
  geometry::Pose4 mid = start;
  mid.x_m += 0.012;
  robot.move_linear(mid, 0.05);
  robot.wait_until_still(10);
  r.tactile = checksum(robot.tactile_image());
  geometry::Pose4 end = mid;
  end.x_m += 0.06;
  robot.move_linear(end, 0.05);
  robot.wait_until_still(10);
  robot.advance(0.5);
  r.pose = robot.world().object_pose(0);
  r.ee = robot.end_effector_pose();
  r.time_s = robot.now_s();
  r.fault = robot.fault();
  r.camera_after = checksum(robot.camera_image());
  return r;
}

TEST(Realism, IdealProfileReproducesTheIdealisedSimulatorBitForBit) {
  // Recorded at 7309216 (before the realism model existed) with the same sequence.
  const PushRecord r = record_push(scene_with(RealismProfile::kIdeal));
  EXPECT_EQ(r.camera, 2062573773.0);
  EXPECT_EQ(r.tactile, 193793.0);
  EXPECT_EQ(r.pose.x_m, 0.32774853702223194);
  EXPECT_EQ(r.pose.y_m, -0.0093900451425055747);
  EXPECT_EQ(r.pose.theta_rad, -0.39006508252583338);
  EXPECT_EQ(r.ee.x_m, 0.247);
  EXPECT_EQ(r.time_s, 2.0079999999998899);
  EXPECT_EQ(r.fault, "");
  EXPECT_EQ(r.camera_after, 2189926612.0);
}

TEST(Realism, RealisticProfileChangesTheTrial) {
  const PushRecord ideal = record_push(scene_with(RealismProfile::kIdeal));
  const PushRecord real = record_push(scene_with(RealismProfile::kRealistic));
  EXPECT_NE(real.camera, ideal.camera);
  EXPECT_NE(real.tactile, ideal.tactile);
  EXPECT_NE(real.pose.x_m, ideal.pose.x_m);
  // Deterministic for a seed.
  const PushRecord again = record_push(scene_with(RealismProfile::kRealistic));
  EXPECT_EQ(again.pose.x_m, real.pose.x_m);
  EXPECT_EQ(again.tactile, real.tactile);
}

TEST(Realism, ParsesTheElementAndOverridesTheProfile) {
  const std::string catalogue = source_path("sim/objects.xml");
  const std::string path = write_temp("realism_ok.xml", R"(<Scene><Catalogue path=")" + catalogue + R"("/>
  <Object type="cuboid" x_mm="300" y_mm="0"/>
  <Realism profile="realistic" hand_eye_mm="2" camera_latency_ms="0"/>
</Scene>)");
  const Scene s = load_scene(path);
  EXPECT_EQ(s.realism.profile, RealismProfile::kRealistic);
  EXPECT_DOUBLE_EQ(s.realism.hand_eye_m, 0.002);
  EXPECT_EQ(s.realism.camera_latency_s, 0.0);
  EXPECT_EQ(s.realism.arm_repeat_m, profile_defaults(RealismProfile::kRealistic).arm_repeat_m);
  EXPECT_EQ(realism_label(s.realism), "realistic+overrides");
  // --realism ideal keeps the explicit attributes on top of the ideal defaults.
  Scene ideal = s;
  set_realism_profile(ideal, "ideal");
  EXPECT_DOUBLE_EQ(ideal.realism.hand_eye_m, 0.002);
  EXPECT_EQ(ideal.realism.arm_repeat_m, 0.0);
  EXPECT_THROW(set_realism_profile(ideal, "perfect"), InputError);
}

TEST(Realism, SceneWithoutTheElementIsIdealAndShippedScenesAreRealistic) {
  const std::string catalogue = source_path("sim/objects.xml");
  const std::string path =
      write_temp("realism_none.xml", R"(<Scene><Catalogue path=")" + catalogue +
                                         R"("/><Object type="cuboid" x_mm="300" y_mm="0"/></Scene>)");
  EXPECT_TRUE(load_scene(path).realism.ideal());
  EXPECT_EQ(realism_label(load_scene(path).realism), "ideal");
  for (const char* shipped : {"sim/scenes/push_single.xml", "sim/scenes/box_packing.xml"}) {
    const Scene s = load_scene(source_path(shipped));
    EXPECT_EQ(s.realism, profile_defaults(RealismProfile::kRealistic)) << shipped;
  }
}

TEST(Realism, BadAttributesNameTheFileLineAndAttribute) {
  const std::string catalogue = source_path("sim/objects.xml");
  auto scene_text = [&](const std::string& realism) {
    return R"(<Scene><Catalogue path=")" + catalogue + R"("/><Object type="cuboid" x_mm="300" y_mm="0"/>
)" + realism +
           "\n</Scene>";
  };
  struct Case {
    std::string element, expected;
  };
  for (const Case& c :
       {Case{R"(<Realism profile="perfect"/>)", ":2: <Realism> 'profile': expected 'ideal' or 'realistic'"},
        Case{R"(<Realism hand_eye_mm="-1"/>)", ":2: <Realism> 'hand_eye_mm': must be >= 0"},
        Case{R"(<Realism hand_eye_mm="abc"/>)", ":2: <Realism> 'hand_eye_mm'"},
        Case{R"(<Realism hand_eye_cm="1"/>)", "hand_eye_cm"}}) {
    const std::string path = write_temp("realism_bad.xml", scene_text(c.element));
    try {
      load_scene(path);
      ADD_FAILURE() << c.element;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("realism_bad.xml"), std::string::npos) << e.what();
    }
  }
}

TEST(Realism, DrawsAreDeterministicPerSeedAndIndependentOfOtherSources) {
  const ErrorModel m = profile_defaults(RealismProfile::kRealistic);
  const TrialErrors a = draw_trial_errors(m, 5, 2), b = draw_trial_errors(m, 5, 2), c = draw_trial_errors(m, 6, 2);
  EXPECT_TRUE(a.X_CameraBelievedTrue.isApprox(b.X_CameraBelievedTrue, 0));
  EXPECT_EQ(a.arm_bias_m, b.arm_bias_m);
  EXPECT_NE(a.arm_bias_m, c.arm_bias_m);
  ASSERT_EQ(a.object_size_m.size(), 2u);
  // Zeroing one source leaves the others' draws as they were.
  ErrorModel no_hand_eye = m;
  no_hand_eye.hand_eye_m = no_hand_eye.hand_eye_rad = 0;
  const TrialErrors d = draw_trial_errors(no_hand_eye, 5, 2);
  EXPECT_EQ(d.arm_bias_m, a.arm_bias_m);
  EXPECT_EQ(d.object_size_m, a.object_size_m);
  EXPECT_TRUE(d.X_CameraBelievedTrue.isApprox(Eigen::Isometry3d::Identity(), 0));
  // The ideal model draws nothing.
  const TrialErrors z = draw_trial_errors(ErrorModel{}, 5, 1);
  EXPECT_EQ(z.focal_scale, 1.0);
  EXPECT_EQ(z.friction_field.scale(0.3, 0.1), 1.0);
}

TEST(Realism, HandEyeErrorMovesTheImage) {
  auto image = [](double mm) {
    SimRobot robot(scene_with(RealismProfile::kIdeal, {{"hand_eye_mm", mm}}), 3);
    return robot.camera_image();
  };
  EXPECT_EQ(checksum(image(0)), checksum(SimRobot(scene_with(RealismProfile::kIdeal), 3).camera_image()));
  EXPECT_NE(checksum(image(2)), checksum(image(0)));
}

TEST(Realism, CameraRealismDrawsShadowsTextureGlassAndTheEndEffector) {
  // Each effect on its own changes the image of the cuboid (the glass, of the glass jar), seen
  // from 130 mm above the table, 10 mm behind the object (the end effector's body is in view).
  auto image = [](std::vector<std::pair<std::string, double>> overrides, const char* object = "glass_jar",
                  double height_m = 0.13) {
    Scene s = scene_with(RealismProfile::kIdeal, std::move(overrides));
    set_object_type(s, 0, object);
    SimRobot robot(s, 3);
    const geometry::Pose2 p = robot.world().object_pose(0);
    EXPECT_TRUE(robot.reset_end_effector({p.x_m - 0.01, p.y_m, height_m, 0.0}));
    return robot.camera_image();
  };
  const cv::Mat plain = image({});
  EXPECT_EQ(checksum(plain), checksum(image({{"shadow_pct", 0}, {"end_effector", 0}})));
  const cv::Mat cuboid = image({}, "cuboid");
  for (const auto& [name, value] :
       std::vector<std::pair<std::string, double>>{{"table_texture_pct", 10}, {"end_effector", 1}}) {
    EXPECT_NE(checksum(image({{name, value}}, "cuboid")), checksum(cuboid)) << name;
  }
  EXPECT_NE(checksum(image({{"glass_transparency_pct", 70}})), checksum(plain));
  EXPECT_EQ(checksum(image({{"glass_transparency_pct", 70}}, "cuboid")), checksum(cuboid));  // glass only
  // Shadows darken the table; the see-through glass shows the (brighter) table through the jar.
  // (From higher up: at 130 mm the cuboid's top edge hides its shadow.)
  EXPECT_LT(cv::sum(image({{"shadow_pct", 50}}, "cuboid", 0.25))[0], cv::sum(image({}, "cuboid", 0.25))[0]);
  EXPECT_GT(cv::sum(image({{"glass_transparency_pct", 70}}))[1], cv::sum(plain)[1]);
  // The end effector is dark and at the image's edge: the border gets darker.
  const cv::Mat drawn = image({{"end_effector", 1}});
  const cv::Rect edge(0, 0, plain.cols, 8), right(plain.cols - 8, 0, 8, plain.rows);
  EXPECT_LT(cv::sum(drawn(edge))[0] + cv::sum(drawn(right))[0], cv::sum(plain(edge))[0] + cv::sum(plain(right))[0]);
  EXPECT_THROW(make_error_model(RealismProfile::kIdeal, {{"end_effector", 0.5}}), std::invalid_argument);
  EXPECT_THROW(make_error_model(RealismProfile::kIdeal, {{"shadow_pct", 120}}), std::invalid_argument);
}

TEST(Realism, IntrinsicsAndDistortionAreRenderedIntoTheImage) {
  const cv::Mat base_image = SimRobot(scene_with(RealismProfile::kIdeal, {{"hand_eye_mm", 0}}), 3).camera_image();
  for (const auto& [name, value] :
       std::vector<std::pair<std::string, double>>{{"focal_pct", 5}, {"principal_px", 3}, {"distortion_k1", -0.2}}) {
    SimRobot robot(scene_with(RealismProfile::kIdeal, {{name, value}}), 3);
    const cv::Mat image = robot.camera_image();
    cv::Mat diff;
    cv::absdiff(image, base_image, diff);
    EXPECT_GT(cv::countNonZero(diff.reshape(1)), 50) << name;
    // Vision is still given the nominal calibration.
    EXPECT_EQ(robot.camera_calibration().intrinsics.fx_px,
              SimRobot(scene_with(RealismProfile::kIdeal), 3).camera_calibration().intrinsics.fx_px);
  }
}

TEST(Realism, RadialDistortionMovesPointsByK1R2) {
  // A single white pixel off-centre moves outward (k1 > 0) by about k1 r^2 of its radius.
  const geometry::PinholeIntrinsics K = geometry::PinholeIntrinsics::from_fov(201, 201, geometry::deg_to_rad(60));
  cv::Mat image(201, 201, CV_8UC1, cv::Scalar(0));
  const int u0 = 170;
  image.at<uchar>(100, u0) = 255;
  const double k1 = 0.1;
  const cv::Mat out = apply_radial_distortion(image, K, k1);
  cv::Point peak;
  cv::minMaxLoc(out, nullptr, nullptr, nullptr, &peak);
  const double x = (u0 - K.cx_px) / K.fx_px;
  const double expected_u = K.cx_px + K.fx_px * x * (1 + k1 * x * x);
  EXPECT_NEAR(peak.x, expected_u, 1.0);
  EXPECT_EQ(peak.y, 100);
  EXPECT_EQ(checksum(apply_radial_distortion(image, K, 0)), checksum(image));
}

TEST(Realism, ArmBiasAndRepeatabilitySeparateReportedFromTruePose) {
  SimRobot ideal(scene_with(RealismProfile::kIdeal), 4);
  EXPECT_EQ(ideal.true_flange_pose(), ideal.end_effector_pose());
  SimRobot biased(scene_with(RealismProfile::kIdeal, {{"arm_bias_mm", 1}}), 4);
  const geometry::Pose4 t = biased.true_flange_pose(), r = biased.end_effector_pose();
  EXPECT_GT(std::hypot(t.x_m - r.x_m, t.y_m - r.y_m, t.z_m - r.z_m), 1e-5);
  // Repeatability: each move ends elsewhere around the commanded pose, by about sigma.
  SimRobot repeat(scene_with(RealismProfile::kIdeal, {{"arm_repeat_mm", 0.05}}), 4);
  geometry::Pose4 target = repeat.end_effector_pose();
  std::vector<double> x_err;
  for (int i = 0; i < 6; ++i) {
    target.x_m += i % 2 ? 0.01 : -0.01;
    ASSERT_TRUE(repeat.move_linear(target, 0.2));
    repeat.wait_until_still(5);
    EXPECT_EQ(repeat.end_effector_pose(), target);
    x_err.push_back(repeat.true_flange_pose().x_m - target.x_m);
  }
  for (double e : x_err) EXPECT_LT(std::abs(e), 4 * 0.05e-3);
  EXPECT_NE(x_err[0], x_err[1]);
}

TEST(Realism, CommandLatencyDelaysTheMotion) {
  SimRobot robot(scene_with(RealismProfile::kIdeal, {{"command_latency_ms", 50}}), 4);
  geometry::Pose4 target = robot.end_effector_pose();
  const geometry::Pose4 start = target;
  target.x_m += 0.02;
  ASSERT_TRUE(robot.move_linear(target, 0.2));
  EXPECT_TRUE(robot.is_moving());
  robot.advance(0.045);
  EXPECT_EQ(robot.end_effector_pose(), start);
  robot.advance(0.02);
  EXPECT_GT(robot.end_effector_pose().x_m, start.x_m);
  EXPECT_TRUE(robot.wait_until_still(5));
  EXPECT_EQ(robot.end_effector_pose(), target);
  // Refusals are still immediate.
  geometry::Pose4 far = target;
  far.x_m = 0.6;
  EXPECT_FALSE(robot.move_linear(far, 0.2));
}

TEST(Realism, CameraLatencyShowsThePast) {
  // Right after a move stops, the late camera still sees the arm on its way.
  auto image_after_move = [](double latency_ms) {
    SimRobot robot(scene_with(RealismProfile::kIdeal, {{"camera_latency_ms", latency_ms}}), 4);
    geometry::Pose4 target = robot.end_effector_pose();
    target.y_m += 0.03;
    EXPECT_TRUE(robot.move_linear(target, 0.2));
    robot.wait_until_still(5);
    const double now = checksum(robot.camera_image());
    robot.advance(0.2);
    return std::pair(now, checksum(robot.camera_image()));
  };
  const auto [late0, settled0] = image_after_move(0);
  const auto [late100, settled100] = image_after_move(100);
  EXPECT_NE(late100, late0);
  // Once the world has been still for longer than the latency, both show the same scene
  // (the noise streams are the same).
  EXPECT_EQ(settled100, settled0);
}

TEST(Realism, TactileImageErrorsAreMadeInTheImage) {
  auto pressed = [](std::vector<std::pair<std::string, double>> overrides) {
    SimRobot robot(scene_with(RealismProfile::kIdeal, std::move(overrides)), 7);
    const geometry::Pose4 start = flange_for_dome(robot.scene(), 0.215, 0.008, 0.0);
    EXPECT_TRUE(robot.reset_end_effector(start));
    cv::Mat before = robot.tactile_image();
    geometry::Pose4 mid = start;
    mid.x_m += 0.012;
    robot.move_linear(mid, 0.05);
    robot.wait_until_still(10);
    return std::pair(before, robot.tactile_image());
  };
  const auto [free0, contact0] = pressed({});
  EXPECT_EQ(cv::countNonZero(free0), 0);
  // Noise on the whole dome, also away from the contact.
  const auto [free_noisy, contact_noisy] = pressed({{"tactile_noise_mm", 0.05}});
  EXPECT_GT(cv::countNonZero(free_noisy), 100);
  // Blur spreads the contact; gain scales it; each changes the image.
  for (const auto& [name, value] : std::vector<std::pair<std::string, double>>{{"tactile_blur_px", 1.5},
                                                                               {"tactile_gain_pct", 10},
                                                                               {"tactile_shear_mm_per_n", 2},
                                                                               {"tactile_latency_ms", 100},
                                                                               {"sensor_mount_mm", 1}}) {
    EXPECT_NE(checksum(pressed({{name, value}}).second), checksum(contact0)) << name;
  }
  // Hysteresis: an image after unloading still shows a share of the last contact.
  cv::Mat previous;
  std::mt19937_64 rng(1);
  cv::Mat loaded(16, 16, CV_64FC1, cv::Scalar(0.002));
  apply_membrane_errors(loaded, {0, 0, 1, 0.1}, Eigen::Vector2d::Zero(), 0.02, previous, rng);
  const cv::Mat unloaded = apply_membrane_errors(cv::Mat(16, 16, CV_64FC1, cv::Scalar(0)), {0, 0, 1, 0.1},
                                                 Eigen::Vector2d::Zero(), 0.02, previous, rng);
  EXPECT_NEAR(unloaded.at<double>(8, 8), 0.0002, 1e-12);
}

TEST(Realism, ShearShiftsTheContactAlongTheTangentialLoad) {
  cv::Mat depth(32, 32, CV_64FC1, cv::Scalar(0)), previous;
  depth.at<double>(16, 16) = 0.001;
  std::mt19937_64 rng(1);
  const double pitch = 0.04 / 32;
  // +y_S is toward lower column numbers.
  const cv::Mat shifted = apply_membrane_errors(depth, {}, Eigen::Vector2d(2 * pitch, 0), 0.02, previous, rng);
  cv::Point peak;
  cv::minMaxLoc(shifted, nullptr, nullptr, nullptr, &peak);
  EXPECT_EQ(peak.x, 14);
  EXPECT_EQ(peak.y, 16);
}

TEST(Realism, SensorMountObjectSizeAndFrictionFieldChangeTheWorld) {
  const Scene ideal = scene_with(RealismProfile::kIdeal);
  SimRobot mount(scene_with(RealismProfile::kIdeal, {{"sensor_mount_mm", 1}}), 4);
  EXPECT_FALSE(mount.world().tactile().p_FlangeDomeCentre_m.isApprox(ideal.tactile.p_FlangeDomeCentre_m, 1e-6));
  EXPECT_EQ(mount.tactile_calibration().p_FlangeDomeCentre_m, ideal.tactile.p_FlangeDomeCentre_m);

  SimRobot size(scene_with(RealismProfile::kIdeal, {{"object_size_mm", 1}}), 4);
  const double r0 = SimRobot(ideal, 4).world().object_spec(0).bounding_radius_m();
  EXPECT_GT(std::abs(size.world().object_spec(0).bounding_radius_m() - r0), 1e-5);
  const ObjectSpec grown = resized(SimRobot(ideal, 4).world().object_spec(0), 0.001);
  EXPECT_NEAR(grown.bounding_radius_m() - r0, 0.001, 1e-9);

  const TrialErrors e = draw_trial_errors(make_error_model(RealismProfile::kIdeal, {{"friction_field_pct", 20}}), 4, 1);
  double lo = 10, hi = 0, sum2 = 0;
  int n = 0;
  for (double x = 0.2; x <= 0.4; x += 0.01) {
    for (double y = -0.15; y <= 0.15; y += 0.01, ++n) {
      const double s = e.friction_field.scale(x, y);
      lo = std::min(lo, s);
      hi = std::max(hi, s);
      sum2 += (s - 1) * (s - 1);
    }
  }
  EXPECT_GT(hi - lo, 0.2);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.2, 0.1);
  // The same open-loop push ends elsewhere on a table whose friction varies.
  auto push_end = [](const Scene& s) {
    SimRobot robot(s, 4);
    EXPECT_TRUE(run_straight_push(robot, {0.215, 0.01, 0.0, 0.08, 0.05, 0.3}).ok);
    return robot.world().object_pose(0);
  };
  const geometry::Pose2 a = push_end(ideal);
  const geometry::Pose2 b = push_end(scene_with(RealismProfile::kIdeal, {{"friction_field_pct", 30}}));
  EXPECT_GT(std::abs(a.theta_rad - b.theta_rad) + std::abs(a.x_m - b.x_m), 1e-4);
}

}  // namespace
}  // namespace c2f::sim
