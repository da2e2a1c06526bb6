#include "perception/mlp_regressor.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "perception/model_error.hpp"

using namespace c2f::perception;

namespace {
void make_data(int n, std::uint64_t seed, cv::Mat& x, cv::Mat& y) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(-1, 1);
  x.create(n, 3, CV_32F);
  y.create(n, 2, CV_32F);
  for (int i = 0; i < n; ++i) {
    const float a = u(rng), b = u(rng), c = u(rng);
    x.at<float>(i, 0) = a;
    x.at<float>(i, 1) = 100 * b;  // badly scaled input
    x.at<float>(i, 2) = c;
    y.at<float>(i, 0) = 3 * a - 2 * b + 10;
    y.at<float>(i, 1) = 0.01f * (a * c + b);
  }
}
}  // namespace

TEST(MlpRegressor, FitsASmoothFunction) {
  cv::Mat x, y, xt, yt;
  make_data(400, 1, x, y);
  make_data(100, 2, xt, yt);
  const MlpRegressor r = MlpRegressor::train(x, y, {.hidden_layers = {16}, .max_iterations = 300});
  const cv::Mat p = r.predict(xt);
  EXPECT_LT(cv::norm(p.col(0) - yt.col(0), cv::NORM_L1) / 100, 0.1);
  EXPECT_LT(cv::norm(p.col(1) - yt.col(1), cv::NORM_L1) / 100, 0.001);
}

TEST(MlpRegressor, SeededTrainingIsReproducibleAndSurvivesSaveLoad) {
  cv::Mat x, y;
  make_data(200, 3, x, y);
  const MlpTrainParams params{.hidden_layers = {8}, .max_iterations = 50, .seed = 42};
  const MlpRegressor a = MlpRegressor::train(x, y, params);
  const MlpRegressor b = MlpRegressor::train(x, y, params);
  EXPECT_EQ(cv::norm(a.predict(x) - b.predict(x), cv::NORM_INF), 0.0);

  const std::string path = (std::filesystem::temp_directory_path() / "c2f_mlp_test.yml").string();
  a.save(path, "test_kind");
  const MlpRegressor loaded = MlpRegressor::load(path, "test_kind", 3);
  EXPECT_LT(cv::norm(a.predict(x) - loaded.predict(x), cv::NORM_INF), 1e-4);
  EXPECT_THROW(MlpRegressor::load(path, "other_kind", 3), ModelError);
  EXPECT_THROW(MlpRegressor::load(path, "test_kind", 4), ModelError);
  std::filesystem::remove(path);
}
