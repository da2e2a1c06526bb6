#include "perception/mlp_regressor.hpp"

#include <fmt/format.h>
#include <filesystem>

#include "perception/model_error.hpp"

namespace c2f::perception {

namespace {

void column_stats(const cv::Mat& data, cv::Mat& mean, cv::Mat& scale) {
  cv::reduce(data, mean, 0, cv::REDUCE_AVG, CV_32F);
  cv::Mat centred = data - cv::repeat(mean, data.rows, 1);
  cv::Mat sq;
  cv::reduce(centred.mul(centred), sq, 0, cv::REDUCE_AVG, CV_32F);
  cv::sqrt(sq, scale);
  for (int j = 0; j < scale.cols; ++j) {
    if (scale.at<float>(0, j) < 1e-6f) scale.at<float>(0, j) = 1.0f;  // constant column
  }
}

cv::Mat normalise(const cv::Mat& data, const cv::Mat& mean, const cv::Mat& scale) {
  cv::Mat out = data - cv::repeat(mean, data.rows, 1);
  return out / cv::repeat(scale, data.rows, 1);
}

/// Standardised inputs, clipped to ±kInputClip: a feature that is almost always constant (an
/// image corner the contact rarely reaches) must not become a 100-sigma outlier.
constexpr double kInputClip = 4.0;
/// One unit of MLP output is this many standard deviations of the linear part's residual.
constexpr double kResidualUnit = 3.0;
cv::Mat normalise_inputs(const cv::Mat& data, const cv::Mat& mean, const cv::Mat& scale) {
  cv::Mat out = normalise(data, mean, scale);
  cv::min(out, kInputClip, out);
  cv::max(out, -kInputClip, out);
  return out;
}

cv::Mat with_bias(const cv::Mat& x) {
  cv::Mat out;
  cv::hconcat(x, cv::Mat::ones(x.rows, 1, CV_32F), out);
  return out;
}

}  // namespace

MlpRegressor MlpRegressor::train(const cv::Mat& inputs, const cv::Mat& outputs, const MlpTrainParams& params) {
  CV_Assert(inputs.type() == CV_32F && outputs.type() == CV_32F && inputs.rows == outputs.rows && inputs.rows > 0);
  MlpRegressor r;
  column_stats(inputs, r.input_mean_, r.input_scale_);
  column_stats(outputs, r.output_mean_, r.output_scale_);
  cv::Mat layers(1, static_cast<int>(params.hidden_layers.size()) + 2, CV_32S);
  layers.at<int>(0, 0) = inputs.cols;
  for (size_t i = 0; i < params.hidden_layers.size(); ++i) {
    layers.at<int>(0, static_cast<int>(i) + 1) = params.hidden_layers[i];
  }
  layers.at<int>(0, layers.cols - 1) = outputs.cols;

  r.mlp_ = cv::ml::ANN_MLP::create();
  r.mlp_->setLayerSizes(layers);
  r.mlp_->setActivationFunction(cv::ml::ANN_MLP::SIGMOID_SYM, 1, 1);
  r.mlp_->setTrainMethod(cv::ml::ANN_MLP::RPROP);
  const int criteria = cv::TermCriteria::MAX_ITER | (params.epsilon > 0 ? cv::TermCriteria::EPS : 0);
  r.mlp_->setTermCriteria(cv::TermCriteria(criteria, params.max_iterations, params.epsilon));
  cv::theRNG().state = params.seed;
  // Inputs are standardised here; OpenCV maps the (standardised) outputs onto the sigmoid's
  // range itself and stores that scaling with the network.
  const cv::Mat x = normalise_inputs(inputs, r.input_mean_, r.input_scale_);
  const cv::Mat y = normalise(outputs, r.output_mean_, r.output_scale_);
  // Ridge least squares: (Xb' Xb + λ I) W = Xb' Y, in double for conditioning.
  cv::Mat xb, yd;
  with_bias(x).convertTo(xb, CV_64F);
  y.convertTo(yd, CV_64F);
  cv::Mat normal = xb.t() * xb;
  normal += cv::Mat::eye(normal.size(), CV_64F) * (params.ridge * inputs.rows);
  cv::Mat w;
  cv::solve(normal, xb.t() * yd, w, cv::DECOMP_CHOLESKY);
  w.convertTo(r.linear_, CV_32F);
  cv::Mat residual = y - with_bias(x) * r.linear_;
  cv::Mat unused_mean;
  column_stats(residual, unused_mean, r.residual_scale_);
  // The MLP's targets: residuals in units of kResidualUnit standard deviations, within the
  // symmetric sigmoid's range (tails beyond are clipped rather than squashing the bulk).
  residual = residual / cv::repeat(r.residual_scale_ * kResidualUnit, residual.rows, 1);
  cv::min(residual, 0.95, residual);
  cv::max(residual, -0.95, residual);
  r.mlp_->train(cv::ml::TrainData::create(x, cv::ml::ROW_SAMPLE, residual),
                cv::ml::ANN_MLP::NO_INPUT_SCALE | cv::ml::ANN_MLP::NO_OUTPUT_SCALE);
  return r;
}

cv::Mat MlpRegressor::predict(const cv::Mat& inputs) const {
  CV_Assert(inputs.type() == CV_32F && inputs.cols == input_size());
  const cv::Mat x = normalise_inputs(inputs, input_mean_, input_scale_);
  cv::Mat residual;
  mlp_->predict(x, residual);
  const cv::Mat y =
      with_bias(x) * linear_ + residual.mul(cv::repeat(residual_scale_ * kResidualUnit, residual.rows, 1));
  return y.mul(cv::repeat(output_scale_, y.rows, 1)) + cv::repeat(output_mean_, y.rows, 1);
}

void MlpRegressor::save(const std::string& path, const std::string& kind) const {
  try {
    cv::FileStorage fs(path, cv::FileStorage::WRITE);
    if (!fs.isOpened()) throw ModelError(fmt::format("{}: cannot write the model file", path));
    fs << "kind" << kind;
    fs << "input_mean" << input_mean_ << "input_scale" << input_scale_;
    fs << "output_mean" << output_mean_ << "output_scale" << output_scale_;
    fs << "linear" << linear_ << "residual_scale" << residual_scale_;
    fs << "metadata"
       << "{";
    for (const auto& [key, value] : metadata_) fs << key << value;
    fs << "}";
    fs << "mlp"
       << "{";
    mlp_->write(fs);
    fs << "}";
  } catch (const cv::Exception& e) {
    throw ModelError(fmt::format("{}: cannot write the model file ({})", path, e.what()));
  }
}

MlpRegressor MlpRegressor::load(const std::string& path, const std::string& kind, int input_size) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw ModelError(fmt::format("{}: model file not found (train it with `c2f train`)", path));
  }
  MlpRegressor r;
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) throw ModelError(fmt::format("{}: cannot open the model file", path));
    const std::string found = fs["kind"].empty() ? std::string{} : static_cast<std::string>(fs["kind"]);
    if (found != kind) {
      throw ModelError(fmt::format("{}: not a '{}' model (kind '{}')", path, kind, found));
    }
    fs["input_mean"] >> r.input_mean_;
    fs["input_scale"] >> r.input_scale_;
    fs["output_mean"] >> r.output_mean_;
    fs["output_scale"] >> r.output_scale_;
    fs["linear"] >> r.linear_;
    fs["residual_scale"] >> r.residual_scale_;
    const cv::FileNode metadata = fs["metadata"];
    if (metadata.isMap()) {
      for (const cv::FileNode& item : metadata) {
        if (item.isReal() || item.isInt()) r.metadata_[item.name()] = static_cast<double>(item);
      }
    }
    r.mlp_ = cv::ml::ANN_MLP::create();
    r.mlp_->read(fs["mlp"]);
  } catch (const cv::Exception& e) {
    throw ModelError(fmt::format("{}: corrupt model file ({})", path, e.err));
  }
  const cv::Mat layers = r.mlp_->getLayerSizes();
  const bool shapes_ok =
      r.input_mean_.type() == CV_32F && r.input_mean_.cols == input_size &&
      r.input_scale_.size() == r.input_mean_.size() && r.output_mean_.type() == CV_32F && r.output_mean_.cols > 0 &&
      r.output_scale_.size() == r.output_mean_.size() && r.linear_.type() == CV_32F &&
      r.linear_.rows == input_size + 1 && r.linear_.cols == r.output_mean_.cols &&
      r.residual_scale_.size() == r.output_mean_.size() && layers.total() >= 2 && layers.at<int>(0) == input_size &&
      layers.at<int>(static_cast<int>(layers.total()) - 1) == r.output_mean_.cols && r.mlp_->isTrained();
  if (!shapes_ok) {
    throw ModelError(
        fmt::format("{}: corrupt model file (expected a '{}' model with {} inputs)", path, kind, input_size));
  }
  return r;
}

}  // namespace c2f::perception
