#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

#include "geometry/units.hpp"
#include "perception/geometric_tactile.hpp"
#include "perception/learned_tactile.hpp"
#include "perception/model_error.hpp"
#include "synthetic.hpp"

using namespace c2f::perception;
using c2f::geometry::deg_to_rad;
using c2f::geometry::mm_to_m;

namespace {
c2f::robot::TactileCalibration calibration() { return {}; }  // R 20 mm, full scale 5 mm
}  // namespace

TEST(Tactile, PixelGridConvention) {
  const cv::Point2d first = tactile_pixel_yz(0, 0, 64, 0.02);
  const cv::Point2d last = tactile_pixel_yz(63, 63, 64, 0.02);
  const double half_pitch = 0.02 / 64;
  EXPECT_NEAR(first.x, 0.02 - half_pitch, 1e-15);  // column 0: y_S near +R
  EXPECT_NEAR(first.y, 0.02 - half_pitch, 1e-15);  // row 0: z_S near +R
  EXPECT_NEAR(last.x, -0.02 + half_pitch, 1e-15);
  EXPECT_NEAR(last.y, -0.02 + half_pitch, 1e-15);
}

TEST(Tactile, NoContactBelowThreshold) {
  cv::Mat image(64, 64, CV_8UC1, cv::Scalar(0));
  image.at<uchar>(10, 10) = kDefaultContactThreshold;
  EXPECT_FALSE(has_contact(image, kDefaultContactThreshold));
  GeometricTactileEstimator geometric;
  const ContactPose pose = geometric.estimate(image, calibration());
  EXPECT_FALSE(pose.in_contact);
  EXPECT_EQ(pose.depth_m, 0.0);
  image.at<uchar>(10, 10) = kDefaultContactThreshold + 1;
  EXPECT_TRUE(has_contact(image, kDefaultContactThreshold));
}

TEST(Tactile, FlatFacePeakSitsAtRSinAlpha) {
  const double alpha = deg_to_rad(30);
  const cv::Mat image = synth::render_flat_contact(calibration(), 64, mm_to_m(2.0), alpha);
  cv::Point peak;
  cv::minMaxLoc(image, nullptr, nullptr, nullptr, &peak);
  EXPECT_NEAR(tactile_pixel_yz(peak.y, peak.x, 64, 0.02).x, 0.02 * std::sin(alpha), 0.0007);
  EXPECT_NEAR(tactile_pixel_yz(peak.y, peak.x, 64, 0.02).y, 0.0, 0.0004);
}

TEST(Tactile, GeometricEstimatorOnFlatFaces) {
  GeometricTactileEstimator geometric;
  for (double depth_mm : {0.5, 1.5, 3.0, 4.5}) {
    for (double angle_deg : {-40.0, -15.0, 0.0, 7.0, 25.0, 44.0}) {
      const cv::Mat image = synth::render_flat_contact(calibration(), 64, mm_to_m(depth_mm), deg_to_rad(angle_deg));
      const ContactPose pose = geometric.estimate(image, calibration());
      ASSERT_TRUE(pose.in_contact);
      EXPECT_NEAR(c2f::geometry::m_to_mm(pose.depth_m), depth_mm, 0.05) << angle_deg;
      EXPECT_NEAR(c2f::geometry::rad_to_deg(pose.angle_rad), angle_deg, 1.5)
          << depth_mm << " mm, " << angle_deg << " deg";
    }
  }
}

TEST(Tactile, RejectsBadImages) {
  GeometricTactileEstimator geometric;
  EXPECT_THROW(geometric.estimate(cv::Mat(), calibration()), std::invalid_argument);
  EXPECT_THROW(geometric.estimate(cv::Mat(64, 32, CV_8UC1, cv::Scalar(0)), calibration()), std::invalid_argument);
  EXPECT_THROW(geometric.estimate(cv::Mat(64, 64, CV_8UC3, cv::Scalar(0)), calibration()), std::invalid_argument);
}

TEST(Tactile, FactoryPicksByName) {
  EXPECT_EQ(make_tactile_estimator("geometric")->name(), "geometric");
  try {
    make_tactile_estimator("neural");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'learned' or 'geometric'"), std::string::npos);
  }
}

TEST(Tactile, MissingOrCorruptModelNamesTheFile) {
  const std::string missing = "/nonexistent/dir/tactile_posenet.yml";
  try {
    make_tactile_estimator("learned", missing);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  const std::string corrupt = (std::filesystem::temp_directory_path() / "c2f_corrupt_tactile.yml").string();
  for (const char* text : {"%YAML:1.0\nkind: tactile_posenet\nmlp: [1, 2\n", "garbage{{{",
                           "%YAML:1.0\nkind: coarse_f\n", "%YAML:1.0\nkind: tactile_posenet\n"}) {
    std::ofstream(corrupt) << text;
    try {
      LearnedTactileEstimator estimator(corrupt);
      FAIL() << text;
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find(corrupt), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove(corrupt);
}

TEST(Tactile, LearnedEstimatorFitsFlatContacts) {
  // A small training run on synthetic flat contacts: the learned estimator must at least match
  // the labels it was trained on, and predict unseen ones.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> depth(0.3, 4.5), angle(-40, 40);
  auto make = [&](int n, cv::Mat& x, cv::Mat& y) {
    for (int i = 0; i < n; ++i) {
      const double d = depth(rng), a = angle(rng);
      const cv::Mat img = synth::render_flat_contact(calibration(), 64, mm_to_m(d), deg_to_rad(a));
      x.push_back(tactile_features(img, calibration()));
      y.push_back(cv::Mat(cv::Matx12f(static_cast<float>(d), static_cast<float>(a))));
    }
  };
  cv::Mat x, y, xt, yt;
  make(300, x, y);
  make(50, xt, yt);
  LearnedTactileEstimator learned(MlpRegressor::train(x, y, {.hidden_layers = {16}, .max_iterations = 150}));
  double depth_err = 0, angle_err = 0;
  for (int i = 0; i < 50; ++i) {
    const cv::Mat img =
        synth::render_flat_contact(calibration(), 64, mm_to_m(yt.at<float>(i, 0)), deg_to_rad(yt.at<float>(i, 1)));
    const ContactPose p = learned.estimate(img, calibration());
    depth_err += std::abs(c2f::geometry::m_to_mm(p.depth_m) - yt.at<float>(i, 0)) / 50;
    angle_err += std::abs(c2f::geometry::rad_to_deg(p.angle_rad) - yt.at<float>(i, 1)) / 50;
  }
  EXPECT_LT(depth_err, 0.15);
  EXPECT_LT(angle_err, 1.5);
}
