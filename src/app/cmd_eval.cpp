// `c2f eval coarse|tactile [--json]`: perception accuracy against simulator ground truth
// (issue 4's acceptance measurements).
#include <fmt/format.h>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/coarse_data.hpp"
#include "app/perception_cli.hpp"
#include "app/progress.hpp"
#include "app/registry.hpp"
#include "app/sim_backend.hpp"
#include "app/tactile_data.hpp"
#include "geometry/units.hpp"
#include "perception/tactile_estimator.hpp"

namespace c2f::app {
namespace {

struct EvalOptions {
  std::string scene = "sim/scenes/push_single.xml";
  std::string catalogue;
  std::string objects;
  std::string models = "models";
  std::string estimator = "learned";
  int n = 0;
  std::uint64_t seed = 1000;
  bool json = false;
  std::string realism;  ///< --realism; empty: the scene's <Realism>
};

struct Stats {
  std::vector<double> values;
  double mean() const {
    double s = 0;
    for (double v : values) s += v;
    return values.empty() ? 0 : s / values.size();
  }
  double stddev() const {
    if (values.size() < 2) return 0;
    const double m = mean();
    double s = 0;
    for (double v : values) s += (v - m) * (v - m);
    return std::sqrt(s / (values.size() - 1));
  }
  nlohmann::ordered_json json() const { return nlohmann::ordered_json::array({mean(), stddev()}); }
};

/// The default scene and models folder are found like `c2f demo` finds its data (the source
/// tree, the install prefix, then the current folder), so `c2f eval` runs from any folder;
/// paths given on the command line are used as they are.
/// The scene with the --realism profile in force.
sim::Scene eval_scene(const EvalOptions& o) {
  sim::Scene scene = load_scene_for_perception(o.scene, o.catalogue);
  if (!o.realism.empty()) sim::set_realism_profile(scene, o.realism);
  return scene;
}

EvalOptions with_data_defaults(EvalOptions o, bool scene_given, bool models_given) {
  if (!scene_given) o.scene = find_data_file(o.scene);
  if (!models_given) o.models = find_data_file(o.models);
  return o;
}

int eval_coarse_command(const EvalOptions& o) {
  const sim::Scene scene = eval_scene(o);
  const std::string default_objects = o.catalogue.empty() ? "cuboid,hexagon,octagon,glass_jar,apple,can" : "";
  const std::vector<sim::ObjectSpec> objects =
      select_objects(scene.catalogue, o.objects.empty() ? default_objects : o.objects);
  const auto f = perception::CoarseModel::load((std::filesystem::path(o.models) / "coarse_f.yml").string(),
                                               perception::kCoarseModelKindF);
  const auto g = perception::CoarseModel::load((std::filesystem::path(o.models) / "coarse_g.yml").string(),
                                               perception::kCoarseModelKindG);
  perception::CoarseReachParams params;
  const auto& meta = g.regressor().metadata();
  if (const auto it = meta.find("pixel_growth_px"); it != meta.end()) params.pixel_growth_px = it->second;
  const int n = o.n > 0 ? o.n : 10;

  nlohmann::ordered_json out;
  out["objects"] = nlohmann::ordered_json::object();
  Stats all_position, all_orientation;
  int failures = 0;
  std::uint64_t seed = o.seed;
  Progress progress("eval coarse", static_cast<int>(objects.size()) * n);
  for (const sim::ObjectSpec& spec : objects) {
    Stats x, y, theta, size, bottleneck, steps;
    for (int i = 0; i < n; ++i) {
      const CoarseTrial t = run_coarse_trial(scene, spec, f, g, params, seed++);
      progress.advance(!t.ok);
      if (!t.ok) {
        ++failures;
        fmt::print(stderr, "{} trial {}: failed: {}\n", spec.name, i, t.reason);
        continue;
      }
      x.values.push_back(t.x_err_mm);
      y.values.push_back(t.y_err_mm);
      size.values.push_back(t.size_err_mm);
      bottleneck.values.push_back(t.bottleneck_err_mm);
      steps.values.push_back(t.f_steps + t.g_steps);
      all_position.values.push_back(std::hypot(t.x_err_mm, t.y_err_mm));
      if (t.theta_err_deg) {
        theta.values.push_back(*t.theta_err_deg);
        all_orientation.values.push_back(*t.theta_err_deg);
      }
    }
    nlohmann::ordered_json entry;
    entry["x_mm"] = x.json();
    entry["y_mm"] = y.json();
    entry["theta_deg"] = spec.symmetry() ? theta.json() : nlohmann::ordered_json(nullptr);
    entry["size_mm"] = size.json();
    out["objects"][spec.name] = entry;
    if (!o.json) {
      fmt::print(
          "{:<10} x {:.2f} ± {:.2f} mm, y {:.2f} ± {:.2f} mm, theta {}, size {:.2f} ± {:.2f} mm"
          " | end effector to bottleneck {:.2f} mm, {:.1f} steps ({} of {} trials)\n",
          spec.name, x.mean(), x.stddev(), y.mean(), y.stddev(),
          spec.symmetry() ? fmt::format("{:.2f} ± {:.2f} deg", theta.mean(), theta.stddev()) : "n/a", size.mean(),
          size.stddev(), bottleneck.mean(), steps.mean(), x.values.size(), n);
    }
  }
  out["realism"] = sim::realism_label(scene.realism);
  out["mean_position_error_mm"] = all_position.mean();
  out["mean_orientation_error_deg"] =
      all_orientation.values.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(all_orientation.mean());
  if (o.json) {
    fmt::print("{}\n", out.dump());
  } else {
    fmt::print("mean position error {:.3f} mm, mean orientation error {:.3f} deg, {} failed trials (realism {})\n",
               all_position.mean(), all_orientation.mean(), failures, sim::realism_label(scene.realism));
  }
  return failures == 0 ? kExitSuccess : kExitTaskFailed;
}

int eval_tactile_command(const EvalOptions& o) {
  const sim::Scene scene = eval_scene(o);
  const std::vector<sim::ObjectSpec> objects = select_objects(scene.catalogue, o.objects);
  const auto estimator =
      perception::make_tactile_estimator(o.estimator,
                                         (std::filesystem::path(o.models) / "tactile_posenet.yml").string());
  const robot::TactileCalibration calib = scene_tactile_calibration(scene);
  const int n = o.n > 0 ? o.n : 1000;
  const std::vector<TactileSample> samples = make_tactile_samples(scene, objects, n, o.seed);
  std::map<std::string, std::pair<Stats, Stats>> by_kind;
  Stats depth, angle;
  int missed = 0;
  for (const TactileSample& s : samples) {
    const perception::ContactPose p = estimator->estimate(s.image, calib);
    if (!p.in_contact) ++missed;
    const double de = std::abs(geometry::m_to_mm(p.depth_m) - s.depth_mm);
    const double ae = std::abs(geometry::rad_to_deg(p.angle_rad) - s.angle_deg);
    depth.values.push_back(de);
    angle.values.push_back(ae);
    by_kind[contact_kind_name(s.kind)].first.values.push_back(de);
    by_kind[contact_kind_name(s.kind)].second.values.push_back(ae);
  }
  if (o.json) {
    fmt::print("{}\n", nlohmann::ordered_json{{"estimator", estimator->name()},
                                              {"realism", sim::realism_label(scene.realism)},
                                              {"depth_mae_mm", depth.mean()},
                                              {"angle_mae_deg", angle.mean()},
                                              {"missed", missed}}
                           .dump());
  } else {
    fmt::print(
        "{} estimator on {} fresh contacts (seed {}, realism {}): depth MAE {:.3f} mm, angle MAE {:.3f} deg, "
        "{} missed\n",
        estimator->name(), samples.size(), o.seed, sim::realism_label(scene.realism), depth.mean(), angle.mean(),
        missed);
    for (const auto& [kind, st] : by_kind) {
      fmt::print("  {:<7} {:>5} contacts: depth MAE {:.3f} mm, angle MAE {:.3f} deg\n", kind, st.first.values.size(),
                 st.first.mean(), st.second.mean());
    }
  }
  return kExitSuccess;
}

}  // namespace

void add_eval_command(CLI::App& app, CommandContext& context) {
  CLI::App* cmd = app.add_subcommand("eval", "Measure perception accuracy against simulator ground truth");
  cmd->require_subcommand(1);
  auto o = std::make_shared<EvalOptions>();
  CLI::App* coarse =
      cmd->add_subcommand("coarse", "Closed-loop coarse localisation from random start poses above random objects");
  CLI::App* tactile = cmd->add_subcommand("tactile", "Contact depth and angle on fresh simulated contacts");
  auto given = std::make_shared<std::vector<std::pair<CLI::Option*, CLI::Option*>>>();  // scene, models
  for (CLI::App* sub : {coarse, tactile}) {
    CLI::Option* scene =
        sub->add_option("--scene", o->scene, "Scene (camera, tactile and catalogue)")->capture_default_str();
    sub->add_option("--catalogue", o->catalogue, "Object catalogue replacing the scene's");
    sub->add_option("--objects", o->objects, "Comma-separated object names");
    CLI::Option* models = sub->add_option("--models", o->models, "Folder of the model files")->capture_default_str();
    given->emplace_back(scene, models);
    sub->add_option("--n", o->n, "Trials per object (coarse, default 10) or contacts (tactile, default 1000)");
    sub->add_option("--seed", o->seed, "First seed")->capture_default_str()->check(seed_range());
    sub->add_flag("--json", o->json, "Machine-readable output");
    add_realism_option(*sub, o->realism);
  }
  tactile->add_option("--estimator", o->estimator, "learned | geometric")
      ->capture_default_str()
      ->check(CLI::IsMember({"learned", "geometric"}));
  coarse->callback([o, given, &context] {
    const auto& [scene, models] = (*given)[0];
    run_reporting_errors(context, [&] {
      return eval_coarse_command(with_data_defaults(*o, scene->count() > 0, models->count() > 0));
    });
  });
  tactile->callback([o, given, &context] {
    const auto& [scene, models] = (*given)[1];
    run_reporting_errors(context, [&] {
      return eval_tactile_command(with_data_defaults(*o, scene->count() > 0, models->count() > 0));
    });
  });
}

}  // namespace c2f::app
