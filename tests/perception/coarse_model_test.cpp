#include "perception/coarse_model.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "geometry/angles.hpp"
#include "geometry/units.hpp"
#include "perception/coarse_reach.hpp"
#include "perception/model_error.hpp"
#include "synthetic.hpp"

using namespace c2f::perception;
using c2f::geometry::deg_to_rad;

TEST(CoarseModel, LabelRoundTripKeepsTheRectangleAngle) {
  for (double deg : {-44.0, -10.0, 0.0, 30.0, 45.0}) {
    const BottleneckTransform t{0.01, -0.02, -0.1, deg_to_rad(deg)};
    const BottleneckTransform back = transform_from_output(coarse_label(t));
    EXPECT_NEAR(back.dx_m, t.dx_m, 1e-6);
    EXPECT_NEAR(back.dy_m, t.dy_m, 1e-6);
    EXPECT_NEAR(back.dz_m, t.dz_m, 1e-6);
    EXPECT_NEAR(*c2f::geometry::symmetric_angle_error(back.dtheta_rad, t.dtheta_rad, c2f::geometry::kPi / 2), 0.0,
                1e-6);
  }
}

TEST(CoarseModel, FeaturesDescribeTheBlobInTheFlangeFrame) {
  const auto camera = synth::test_camera();
  const c2f::geometry::Pose4 ee{0, 0, 0.2, 0};
  const cv::Mat image = synth::render_box_top(camera, ee, {0.03, 0.02, deg_to_rad(20)}, 0.04, 0.03, 0.0);
  const auto f = coarse_features(image, camera.intrinsics, 0.2);
  ASSERT_TRUE(f);
  ASSERT_EQ(f->cols, kCoarseFeatureCount);
  const int base = kCoarseImageSide * kCoarseImageSide;
  EXPECT_NEAR(f->at<float>(0, base + 0), 0.03 / 0.2, 0.005);  // x / z
  EXPECT_NEAR(f->at<float>(0, base + 1), 0.02 / 0.2, 0.005);  // y / z
  EXPECT_NEAR(f->at<float>(0, base + 2), 0.03, 0.001);        // x
  EXPECT_NEAR(f->at<float>(0, base + 7), std::cos(4 * deg_to_rad(20)), 0.05);
  EXPECT_NEAR(f->at<float>(0, base + 8), std::sin(4 * deg_to_rad(20)), 0.05);

  const cv::Mat blank(256, 256, CV_8UC3, cv::Scalar(200, 200, 200));
  EXPECT_FALSE(coarse_features(blank, camera.intrinsics, 0.2).has_value());
}

TEST(CoarseModel, MissingOrCorruptModelNamesTheFile) {
  const std::string missing = "/nonexistent/models/coarse_f.yml";
  try {
    CoarseModel::load(missing, kCoarseModelKindF);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos);
  }
  const std::string corrupt = (std::filesystem::temp_directory_path() / "c2f_coarse_g.yml").string();
  std::ofstream(corrupt) << "%YAML:1.0\nkind: coarse_g\ninput_mean: 3\n";
  try {
    CoarseModel::load(corrupt, kCoarseModelKindG);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(corrupt), std::string::npos) << e.what();
  }
  std::filesystem::remove(corrupt);
}

TEST(CoarseReach, OutlineHeightFromTwoViews) {
  // An outline 50 mm across at 40 mm height, f = 200 px: 10000 / (z - h) px.
  const double s1 = 200 * 0.05 / (0.13 - 0.04), s2 = 200 * 0.05 / (0.18 - 0.04);
  EXPECT_NEAR(*outline_height_from_two_views(0.13, s1, 0.18, s2), 0.04, 1e-12);
  EXPECT_FALSE(outline_height_from_two_views(0.13, s2, 0.18, s1).has_value());  // grew with height
  EXPECT_FALSE(outline_height_from_two_views(0.18, s1, 0.13, s2).has_value());
}

TEST(CoarseReach, FailsWithAReasonWhenNothingIsInView) {
  cv::Mat x(8, kCoarseFeatureCount, CV_32F), y(8, kCoarseOutputCount, CV_32F);
  cv::randu(x, 0, 1);
  cv::randu(y, -1, 1);
  const CoarseModel model(MlpRegressor::train(x, y, {.hidden_layers = {2}, .max_iterations = 1}));
  CoarseReachPlanner planner(model, model, {});
  const auto camera = synth::test_camera();
  const cv::Mat blank(256, 256, CV_8UC3, cv::Scalar(200, 200, 200));
  const CoarseStep step = planner.step(blank, camera, {0.3, 0, 0.25, 0});
  EXPECT_EQ(step.phase, CoarsePhase::kFailed);
  EXPECT_NE(step.reason.find("no object in view"), std::string::npos);
  EXPECT_EQ(planner.phase(), CoarsePhase::kFailed);
}
