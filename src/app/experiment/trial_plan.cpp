#include "app/experiment/trial_plan.hpp"

#include <fmt/format.h>

#include "sim/input_error.hpp"

namespace c2f::app::experiment {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace

std::uint64_t trial_seed(std::uint64_t run_seed, const std::string& object, int repetition) {
  std::uint64_t s = splitmix64(run_seed);
  s = splitmix64(s ^ fnv1a(object));
  s = splitmix64(s ^ static_cast<std::uint64_t>(repetition));
  return s >> 1;  // fits the database's signed 64-bit seed column
}

std::vector<TrialSpec> fine_plan(const std::vector<std::string>& objects, const std::vector<std::string>& methods,
                                 int trials, const std::vector<sim::NamedPose>& initial_positions,
                                 std::uint64_t run_seed) {
  std::vector<TrialSpec> plan;
  const int positions = static_cast<int>(initial_positions.size());
  for (const std::string& object : objects) {
    for (const std::string& method : methods) {
      for (int j = 0; j < trials; ++j) {
        TrialSpec t;
        t.index = static_cast<int>(plan.size());
        t.object = object;
        t.method = method;
        t.position_index = j % positions;
        t.orientation_index = (j / positions) % 2;
        t.initial_name = initial_positions[static_cast<std::size_t>(t.position_index)].name;
        t.seed = trial_seed(run_seed, object, j);
        plan.push_back(std::move(t));
      }
    }
  }
  return plan;
}

std::vector<TrialSpec> coarse_plan(const std::vector<std::string>& objects, int trials, std::uint64_t run_seed) {
  std::vector<TrialSpec> plan;
  for (const std::string& object : objects) {
    for (int j = 0; j < trials; ++j) {
      TrialSpec t;
      t.index = static_cast<int>(plan.size());
      t.object = object;
      t.method = "coarse";
      t.seed = trial_seed(run_seed, "coarse/" + object, j);
      plan.push_back(std::move(t));
    }
  }
  return plan;
}

sim::Scene fine_trial_scene(const sim::Scene& base, const TrialSpec& spec) {
  sim::Scene scene = base;
  sim::set_object_type(scene, 0, spec.object);
  const sim::NamedPose* initial = scene.find_initial_pose(spec.initial_name);
  if (initial == nullptr)
    throw sim::InputError(fmt::format("{}: no <InitialPose name=\"{}\">", scene.path, spec.initial_name));
  const geometry::Pose2& p = initial->pose;
  const geometry::Pose2& d = scene.perturbation;
  sim::SceneObject& o = scene.objects[0];
  o.x_m = {p.x_m - d.x_m, p.x_m + d.x_m};
  o.y_m = {p.y_m - d.y_m, p.y_m + d.y_m};
  o.theta_rad = spec.orientation_index == 0 ? sim::Range{p.theta_rad - d.theta_rad, p.theta_rad}
                                            : sim::Range{p.theta_rad, p.theta_rad + d.theta_rad};
  return scene;
}

sim::Scene coarse_trial_scene(const sim::Scene& base, const TrialSpec& spec, const PlacementRegion& region) {
  sim::Scene scene = base;
  sim::set_object_type(scene, 0, spec.object);
  sim::SceneObject& o = scene.objects[0];
  o.x_m = {region.x_min_m, region.x_max_m};
  o.y_m = {region.y_min_m, region.y_max_m};
  o.theta_rad = {region.theta_min_rad, region.theta_max_rad};
  return scene;
}

}  // namespace c2f::app::experiment
