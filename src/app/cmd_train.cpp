// `c2f train coarse|tactile`: trains the perception models from `c2f collect` data, seeded and
// reproducible, printing training and validation error (issue 4).
#include <fmt/format.h>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numeric>
#include <random>

#include "app/perception_cli.hpp"
#include "app/registry.hpp"
#include "geometry/angles.hpp"
#include "geometry/units.hpp"
#include "perception/coarse_model.hpp"
#include "perception/learned_tactile.hpp"

namespace c2f::app {
namespace {

struct TrainOptions {
  std::string data;
  std::string out_dir = "models";
  std::uint64_t seed = 1;
  int iterations = 0;  ///< 0: the default of each model (coarse 300, tactile 1000)
  double validation_fraction = 0.2;
};

/// Seeded split of row indices into training and validation.
void split(int rows, double validation_fraction, std::uint64_t seed, std::vector<int>& train,
           std::vector<int>& validation) {
  std::vector<int> order(rows);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  const int n_val = static_cast<int>(std::lround(rows * validation_fraction));
  validation.assign(order.begin(), order.begin() + n_val);
  train.assign(order.begin() + n_val, order.end());
  std::sort(train.begin(), train.end());
  std::sort(validation.begin(), validation.end());
}

cv::Mat rows_of(const cv::Mat& m, const std::vector<int>& idx) {
  cv::Mat out(static_cast<int>(idx.size()), m.cols, m.type());
  for (size_t i = 0; i < idx.size(); ++i) m.row(idx[i]).copyTo(out.row(static_cast<int>(i)));
  return out;
}

/// Mean absolute errors of coarse predictions: dx, dy, dz (mm), dθ (deg, modulo 90°).
std::array<double, 4> coarse_errors(const perception::MlpRegressor& model, const cv::Mat& x, const cv::Mat& y) {
  const cv::Mat p = model.predict(x);
  std::array<double, 4> e{0, 0, 0, 0};
  for (int i = 0; i < x.rows; ++i) {
    const perception::BottleneckTransform a = perception::transform_from_output(p.row(i));
    const perception::BottleneckTransform b = perception::transform_from_output(y.row(i));
    e[0] += std::abs(a.dx_m - b.dx_m) * 1e3;
    e[1] += std::abs(a.dy_m - b.dy_m) * 1e3;
    e[2] += std::abs(a.dz_m - b.dz_m) * 1e3;
    e[3] +=
        std::abs(geometry::rad_to_deg(*geometry::symmetric_angle_error(a.dtheta_rad, b.dtheta_rad, geometry::kPi / 2)));
  }
  for (double& v : e) v /= std::max(1, x.rows);
  return e;
}

perception::MlpRegressor train_coarse_model(const std::string& name, const cv::Mat& x, const cv::Mat& y,
                                            const TrainOptions& o) {
  std::vector<int> train, val;
  split(x.rows, o.validation_fraction, o.seed, train, val);
  const cv::Mat xt = rows_of(x, train), yt = rows_of(y, train);
  const cv::Mat xv = rows_of(x, val), yv = rows_of(y, val);
  fmt::print("model {}: {} training / {} validation views, {} iterations\n", name, xt.rows, xv.rows,
             o.iterations > 0 ? o.iterations : 300);
  perception::MlpRegressor model = perception::MlpRegressor::train(
      xt, yt, {.hidden_layers = {64, 32}, .max_iterations = o.iterations > 0 ? o.iterations : 300, .seed = o.seed});
  const auto et = coarse_errors(model, xt, yt), ev = coarse_errors(model, xv, yv);
  fmt::print("  training   MAE: dx {:.2f} mm, dy {:.2f} mm, dz {:.2f} mm, dtheta {:.2f} deg\n", et[0], et[1], et[2],
             et[3]);
  fmt::print("  validation MAE: dx {:.2f} mm, dy {:.2f} mm, dz {:.2f} mm, dtheta {:.2f} deg\n", ev[0], ev[1], ev[2],
             ev[3]);
  return model;
}

/// The pixel growth (px) that makes the blob rectangle's sides match the true ones on plane G.
double calibrate_pixel_growth(const cv::Mat& calibration, double fx_px) {
  double sum = 0;
  for (int i = 0; i < calibration.rows; ++i) {
    const float* r = calibration.ptr<float>(i);
    const double px_per_m = fx_px / r[4];
    sum += (r[2] * px_per_m - r[0]) + (r[3] * px_per_m - r[1]);
  }
  return calibration.rows > 0 ? sum / (2.0 * calibration.rows) : 1.0;
}

int train_coarse_command(const TrainOptions& o, double fx_px) {
  const std::string path = o.data.empty() ? "models/datasets/coarse.yml.gz" : o.data;
  cv::FileStorage fs = open_dataset(path, "coarse");
  const cv::Mat dx = read_matrix(fs, path, "d_features", perception::kCoarseFeatureCount);
  const cv::Mat dy = read_matrix(fs, path, "d_labels", perception::kCoarseOutputCount);
  const cv::Mat gx = read_matrix(fs, path, "g_features", perception::kCoarseFeatureCount);
  const cv::Mat gy = read_matrix(fs, path, "g_labels", perception::kCoarseOutputCount);
  const cv::Mat calibration = read_matrix(fs, path, "g_calibration", 5);
  if (dx.rows != dy.rows || gx.rows != gy.rows)
    throw UsageError(fmt::format("{}: features and labels differ in length", path));
  std::filesystem::create_directories(o.out_dir);
  perception::MlpRegressor f = train_coarse_model("f (region D)", dx, dy, o);
  perception::MlpRegressor g = train_coarse_model("g (plane G)", gx, gy, o);
  const double growth = calibrate_pixel_growth(calibration, fx_px);
  g.metadata()["pixel_growth_px"] = growth;
  fmt::print("pixel growth of the blob rectangle (calibrated on {} G views): {:.3f} px\n", calibration.rows, growth);
  const std::string f_path = (std::filesystem::path(o.out_dir) / "coarse_f.yml").string();
  const std::string g_path = (std::filesystem::path(o.out_dir) / "coarse_g.yml").string();
  f.save(f_path, perception::kCoarseModelKindF);
  g.save(g_path, perception::kCoarseModelKindG);
  fmt::print("wrote {} and {}\n", f_path, g_path);
  return kExitSuccess;
}

int train_tactile_command(const TrainOptions& o) {
  const std::string path = o.data.empty() ? "models/datasets/tactile.yml.gz" : o.data;
  cv::FileStorage fs = open_dataset(path, "tactile");
  const cv::Mat x = read_matrix(fs, path, "features", perception::kTactileFeatureCount);
  const cv::Mat y = read_matrix(fs, path, "labels", 2);
  if (x.rows != y.rows) throw UsageError(fmt::format("{}: features and labels differ in length", path));
  std::vector<int> train, val;
  split(x.rows, o.validation_fraction, o.seed, train, val);
  const cv::Mat xt = rows_of(x, train), yt = rows_of(y, train), xv = rows_of(x, val), yv = rows_of(y, val);
  const int iterations = o.iterations > 0 ? o.iterations : 1000;
  fmt::print("tactile PoseNet: {} training / {} validation contacts, {} iterations\n", xt.rows, xv.rows, iterations);
  const perception::MlpRegressor model =
      perception::MlpRegressor::train(xt, yt, {.hidden_layers = {32}, .max_iterations = iterations, .seed = o.seed});
  for (const auto& [name, xs, ys] : {std::tuple{"training  ", xt, yt}, std::tuple{"validation", xv, yv}}) {
    const cv::Mat p = model.predict(xs);
    const double depth = cv::norm(p.col(0) - ys.col(0), cv::NORM_L1) / xs.rows;
    const double angle = cv::norm(p.col(1) - ys.col(1), cv::NORM_L1) / xs.rows;
    const double g_depth = cv::norm(xs.col(perception::kTactileGeometricDepthIndex) - ys.col(0), cv::NORM_L1) / xs.rows;
    const double g_angle = cv::norm(xs.col(perception::kTactileGeometricAngleIndex) - ys.col(1), cv::NORM_L1) / xs.rows;
    fmt::print("  {} MAE: learned depth {:.3f} mm, angle {:.2f} deg; geometric depth {:.3f} mm, angle {:.2f} deg\n",
               name, depth, angle, g_depth, g_angle);
  }
  std::filesystem::create_directories(o.out_dir);
  const std::string out = (std::filesystem::path(o.out_dir) / "tactile_posenet.yml").string();
  model.save(out, perception::kTactileModelKind);
  fmt::print("wrote {}\n", out);
  return kExitSuccess;
}

}  // namespace

void add_train_command(CLI::App& app, CommandContext& context) {
  CLI::App* cmd = app.add_subcommand("train", "Train the perception models (seeded, reproducible)");
  cmd->require_subcommand(1);
  auto o = std::make_shared<TrainOptions>();
  auto scene = std::make_shared<std::string>("sim/scenes/push_single.xml");
  for (const char* which : {"coarse", "tactile"}) {
    const bool coarse = std::string(which) == "coarse";
    CLI::App* sub =
        cmd->add_subcommand(which,
                            coarse ? "Models f (region D) and g (plane G) -> models/coarse_f.yml, models/coarse_g.yml"
                                   : "Tactile contact pose -> models/tactile_posenet.yml");
    sub->add_option("--data", o->data,
                    coarse ? "Dataset (default models/datasets/coarse.yml.gz)"
                           : "Dataset (default models/datasets/tactile.yml.gz)");
    sub->add_option("--out-dir", o->out_dir, "Where to write the model files")->capture_default_str();
    sub->add_option("--seed", o->seed, "Seed of the split and the weight initialisation")
        ->capture_default_str()
        ->check(seed_range());
    sub->add_option("--iterations", o->iterations,
                    coarse ? "Training iterations (RPROP, default 300)" : "Training iterations (RPROP, default 1000)")
        ->check(CLI::Range(1, 100000));
    if (coarse) {
      sub->add_option("--scene", *scene, "Scene giving the camera intrinsics (pixel-growth calibration)")
          ->capture_default_str();
      sub->callback([o, scene, &context] {
        run_reporting_errors(context, [&] {
          const sim::Scene s = sim::load_scene(*scene);
          const double fx =
              geometry::PinholeIntrinsics::from_fov(s.camera.width_px, s.camera.height_px, s.camera.fov_rad).fx_px;
          return train_coarse_command(*o, fx);
        });
      });
    } else {
      sub->callback([o, &context] { run_reporting_errors(context, [&] { return train_tactile_command(*o); }); });
    }
  }
}

}  // namespace c2f::app
