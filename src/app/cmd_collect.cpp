// `c2f collect coarse|tactile`: self-supervised datasets from the simulator (issue 4).
#include <fmt/format.h>
#include <filesystem>
#include <memory>

#include "app/coarse_data.hpp"
#include "app/perception_cli.hpp"
#include "app/registry.hpp"
#include "app/tactile_data.hpp"
#include "perception/learned_tactile.hpp"

namespace c2f::app {
namespace {

struct CollectOptions {
  std::string scene = "sim/scenes/push_single.xml";
  std::string catalogue;
  std::string objects;
  std::string out;
  int n = 0;
  int g_views = 800;
  std::uint64_t seed = 1;
};

void ensure_parent(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
}

int collect_coarse_command(const CollectOptions& o) {
  const sim::Scene scene = load_scene_for_perception(o.scene, o.catalogue);
  const std::vector<sim::ObjectSpec> objects = select_objects(scene.catalogue, o.objects);
  CoarseCollectOptions options;
  options.lines_per_object = o.n > 0 ? o.n : 300;
  options.g_views_per_object = o.g_views;
  options.seed = o.seed;
  fmt::print(stderr, "collecting coarse data: {} objects, {} lines through D and {} views on G each\n", objects.size(),
             options.lines_per_object, options.g_views_per_object);
  const CoarseDataset data = collect_coarse(scene, objects, options, true);
  const std::string out = o.out.empty() ? "models/datasets/coarse.yml.gz" : o.out;
  ensure_parent(out);
  cv::FileStorage fs(out, cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw UsageError(fmt::format("{}: cannot write", out));
  fs << "kind"
     << "coarse"
     << "seed" << static_cast<int>(o.seed);
  fs << "d_features" << data.d_features << "d_labels" << data.d_labels;
  fs << "g_features" << data.g_features << "g_labels" << data.g_labels;
  fs << "g_calibration" << data.g_calibration;
  fmt::print("wrote {}: D {} views, G {} views ({} views without a blob skipped)\n", out, data.d_features.rows,
             data.g_features.rows, data.skipped);
  return kExitSuccess;
}

int collect_tactile_command(const CollectOptions& o) {
  const sim::Scene scene = load_scene_for_perception(o.scene, o.catalogue);
  const std::vector<sim::ObjectSpec> objects = select_objects(scene.catalogue, o.objects);
  const int n = o.n > 0 ? o.n : 6000;
  fmt::print(stderr, "collecting {} tactile contacts on {} objects\n", n, objects.size());
  const std::vector<TactileSample> samples = make_tactile_samples(scene, objects, n, o.seed);
  const robot::TactileCalibration calib = scene_tactile_calibration(scene);
  cv::Mat features, labels, kinds;
  for (const TactileSample& s : samples) {
    features.push_back(perception::tactile_features(s.image, calib));
    labels.push_back(cv::Mat(cv::Matx12f(static_cast<float>(s.depth_mm), static_cast<float>(s.angle_deg))));
    kinds.push_back(static_cast<float>(s.kind));
  }
  const std::string out = o.out.empty() ? "models/datasets/tactile.yml.gz" : o.out;
  ensure_parent(out);
  cv::FileStorage fs(out, cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw UsageError(fmt::format("{}: cannot write", out));
  fs << "kind"
     << "tactile"
     << "seed" << static_cast<int>(o.seed);
  fs << "features" << features << "labels" << labels << "contact_kinds" << kinds;
  fmt::print("wrote {}: {} contacts\n", out, samples.size());
  return kExitSuccess;
}

void add_common(CLI::App* cmd, CollectOptions& o) {
  cmd->add_option("--scene", o.scene, "Scene whose camera/tactile parameters and catalogue are used")
      ->capture_default_str();
  cmd->add_option("--catalogue", o.catalogue, "Object catalogue replacing the scene's");
  cmd->add_option("--objects", o.objects, "Comma-separated object names (default: all in the catalogue)");
  cmd->add_option("--seed", o.seed, "Random seed")->capture_default_str()->check(seed_range());
}

}  // namespace

void add_collect_command(CLI::App& app, CommandContext& context) {
  CLI::App* cmd = app.add_subcommand("collect", "Collect perception training data in simulation");
  cmd->require_subcommand(1);
  auto options = std::make_shared<CollectOptions>();

  CLI::App* coarse =
      cmd->add_subcommand("coarse", "Camera views in region D and on plane G, labelled with the bottleneck transform");
  add_common(coarse, *options);
  coarse->add_option("--n", options->n, "Straight lines through region D per object (5 views each; default 300)");
  coarse->add_option("--g-views", options->g_views, "Views on plane G per object")->capture_default_str();
  coarse->add_option("--out", options->out, "Output file (default models/datasets/coarse.yml.gz)");
  coarse->callback(
      [options, &context] { run_reporting_errors(context, [&] { return collect_coarse_command(*options); }); });

  CLI::App* tactile =
      cmd->add_subcommand("tactile",
                          "Random tactile contacts (faces, edges, curved surfaces), depth 0-5 mm, angle +-45 deg");
  add_common(tactile, *options);
  tactile->add_option("--n", options->n, "Number of contacts (default 6000)");
  tactile->add_option("--out", options->out, "Output file (default models/datasets/tactile.yml.gz)");
  tactile->callback(
      [options, &context] { run_reporting_errors(context, [&] { return collect_tactile_command(*options); }); });
}

}  // namespace c2f::app
