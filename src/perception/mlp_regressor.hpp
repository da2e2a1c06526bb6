#pragma once
// A multi-layer perceptron regressor (cv::ml::ANN_MLP) with its input and output normalisation,
// saved to and loaded from one OpenCV FileStorage file (.yml).
#include <cstdint>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>
#include <string>
#include <vector>

namespace c2f::perception {

struct MlpTrainParams {
  /// Hidden layer sizes.
  std::vector<int> hidden_layers{64, 32};
  int max_iterations = 300;
  /// Stop when the relative change of the training error falls below this; 0 = run all iterations.
  double epsilon = 0;
  /// Seeds OpenCV's RNG, which initialises the weights.
  std::uint64_t seed = 1;
  /// Ridge (Tikhonov) weight of the linear part, on standardised inputs.
  double ridge = 1e-3;
};

class MlpRegressor {
 public:
  /// Trains on rows of `inputs` (CV_32F, one sample a row) → rows of `outputs` (CV_32F).
  /// Inputs and outputs are standardised (mean 0, std 1 per column) inside.
  static MlpRegressor train(const cv::Mat& inputs, const cv::Mat& outputs, const MlpTrainParams& params);

  /// Loads `path`, checking that it holds a model of `kind` with `input_size` inputs.
  /// Throws ModelError naming the file when it is missing, corrupt or of another kind.
  static MlpRegressor load(const std::string& path, const std::string& kind, int input_size);

  /// Writes the model as `kind`; throws ModelError naming the file when it cannot.
  void save(const std::string& path, const std::string& kind) const;

  /// Predicts one output row (CV_32F) per input row (CV_32F).
  cv::Mat predict(const cv::Mat& inputs) const;

  int input_size() const { return input_mean_.cols; }
  /// Named numbers stored with the model (calibration that belongs to it).
  std::map<std::string, double>& metadata() { return metadata_; }
  const std::map<std::string, double>& metadata() const { return metadata_; }
  int output_size() const { return output_mean_.cols; }

 private:
  cv::Ptr<cv::ml::ANN_MLP> mlp_;
  cv::Mat input_mean_, input_scale_, output_mean_, output_scale_;  // 1 x n, CV_32F
  cv::Mat linear_;  // (inputs + 1) x outputs, CV_32F, on standardised data (last row: bias)
  cv::Mat residual_scale_;
  std::map<std::string, double> metadata_;  // 1 x outputs, CV_32F: the MLP learns residual / residual_scale
};

}  // namespace c2f::perception
