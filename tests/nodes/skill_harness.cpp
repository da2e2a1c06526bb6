#include "skill_harness.hpp"

#include <stdexcept>

namespace c2f::nodes::testing {

std::string source_path(const std::string& relative) { return std::string(C2F_SOURCE_DIR) + "/" + relative; }

SkillHarness::SkillHarness(const std::string& scene_relative, const geometry::Pose2& object_pose, std::uint64_t seed,
                           const std::string& object_type) {
  sim::Scene scene = sim::load_scene(source_path(scene_relative));
  if (!object_type.empty()) sim::set_object_type(scene, 0, object_type);
  // The skills' unit tests run on the ideal model (sim/realism.hpp); under the realistic one
  // they are measured by `c2f experiment` (docs/results.md).
  sim::set_realism_profile(scene, sim::RealismProfile::kIdeal);
  std::vector<sim::PlacedObject> objects = sim::sample_objects(scene, seed);
  objects.resize(1);
  objects[0].pose = object_pose;
  robot_ = std::make_unique<sim::SimRobot>(scene, objects, seed);
  make_context();
}

SkillHarness::SkillHarness(const std::string& scene_relative,
                           const std::vector<std::pair<std::string, geometry::Pose2>>& placed, std::uint64_t seed) {
  sim::Scene scene = sim::load_scene(source_path(scene_relative));
  std::vector<sim::PlacedObject> objects;
  for (const auto& [type, pose] : placed) {
    const sim::ObjectSpec* spec = scene.catalogue.find(type);
    if (spec == nullptr) throw std::invalid_argument("SkillHarness: unknown object type " + type);
    objects.push_back({type + std::to_string(objects.size()), *spec, pose});
  }
  robot_ = std::make_unique<sim::SimRobot>(scene, objects, seed);
  make_context();
}

void SkillHarness::make_context() {
  context_ = std::make_shared<SkillContext>();
  context_->robot = robot_.get();
  context_->models_dir = source_path("models");
  clock_ = std::make_shared<bt::ManualClock>(0.0);
  factory_ = std::make_unique<bt::Factory>();
  factory_->set_clock(clock_);
  register_skills(*factory_, context_);
}

void SkillHarness::load(const std::string& body) {
  const std::string xml =
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\"><BehaviorTree ID=\"T\">" + body + "</BehaviorTree></root>";
  tree_ = std::make_unique<bt::Tree>(factory_->create_tree_from_text(xml, "<test>", root_));
}

bt::NodeStatus SkillHarness::tick() {
  const bt::NodeStatus s = tree_->tick_once();
  ++ticks_;
  robot_->advance(0.02);
  clock_->advance(0.02);
  return s;
}

bt::NodeStatus SkillHarness::run(int max_ticks) {
  bt::NodeStatus s = bt::NodeStatus::kRunning;
  for (int i = 0; i < max_ticks && s == bt::NodeStatus::kRunning; ++i) s = tick();
  return s;
}

}  // namespace c2f::nodes::testing
