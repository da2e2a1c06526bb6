// The experiment harness's pure parts: trial plans and seeds, trial scenes, the paper's rows,
// port overrides, progress. (The parallel runner: parallel_runner_test.cpp.)
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "app/experiment/paper_reference.hpp"
#include "app/experiment/port_overrides.hpp"
#include "app/experiment/trial_plan.hpp"
#include "bt/factory.hpp"
#include "nodes/register_skills.hpp"
#include "sim/input_error.hpp"

namespace c2f::app::experiment {
namespace {

std::vector<sim::NamedPose> three_positions() {
  return {{"left", {0.27, 0.07, 0}}, {"centre", {0.27, 0, 0}}, {"right", {0.27, -0.07, 0}}};
}

TEST(TrialSeed, DependsOnEveryInputAndIsStable) {
  EXPECT_EQ(trial_seed(1, "cuboid", 0), trial_seed(1, "cuboid", 0));
  std::set<std::uint64_t> seeds;
  for (std::uint64_t run : {1u, 2u})
    for (const char* object : {"cuboid", "hexagon"})
      for (int j = 0; j < 5; ++j) seeds.insert(trial_seed(run, object, j));
  EXPECT_EQ(seeds.size(), 20u);
  for (std::uint64_t s : seeds) EXPECT_LT(s, 1ULL << 63);  // fits SQLite's signed integers
}

TEST(FinePlan, ObjectsMethodsRoundRobinPositionsAndSharedStarts) {
  const auto plan = fine_plan({"cuboid", "hexagon"}, {"single", "multi"}, 30, three_positions(), 7);
  ASSERT_EQ(plan.size(), 120u);
  for (std::size_t i = 0; i < plan.size(); ++i) EXPECT_EQ(plan[i].index, static_cast<int>(i));
  EXPECT_EQ(plan[0].object, "cuboid");
  EXPECT_EQ(plan[0].method, "single");
  EXPECT_EQ(plan[30].method, "multi");
  EXPECT_EQ(plan[60].object, "hexagon");
  int per_position[3] = {0, 0, 0};
  int per_orientation[2] = {0, 0};
  for (int j = 0; j < 30; ++j) {
    ++per_position[plan[static_cast<std::size_t>(j)].position_index];
    ++per_orientation[plan[static_cast<std::size_t>(j)].orientation_index];
    // The single- and multi-stage trial j of an object start alike.
    EXPECT_EQ(plan[static_cast<std::size_t>(j)].seed, plan[static_cast<std::size_t>(30 + j)].seed);
    EXPECT_EQ(plan[static_cast<std::size_t>(j)].initial_name, plan[static_cast<std::size_t>(30 + j)].initial_name);
  }
  EXPECT_EQ(per_position[0], 10);
  EXPECT_EQ(per_position[1], 10);
  EXPECT_EQ(per_position[2], 10);
  EXPECT_EQ(per_orientation[0], 15);
  EXPECT_EQ(per_orientation[1], 15);
  EXPECT_EQ(plan[1].initial_name, "centre");
  EXPECT_NE(plan[0].seed, plan[60].seed);  // objects differ
}

TEST(CoarsePlan, TrialsPerObject) {
  const auto plan = coarse_plan({"cuboid", "octagon"}, 10, 3);
  ASSERT_EQ(plan.size(), 20u);
  EXPECT_EQ(plan[10].object, "octagon");
  for (const auto& t : plan) EXPECT_EQ(t.method, "coarse");
  EXPECT_NE(plan[0].seed, plan[1].seed);
}

sim::Scene test_scene() {
  sim::Scene scene;
  scene.path = "test.xml";
  sim::ObjectSpec cuboid;
  cuboid.name = "cuboid";
  sim::ObjectSpec hexagon;
  hexagon.name = "hexagon";
  scene.catalogue.objects = {cuboid, hexagon};
  sim::SceneObject o;
  o.name = "object";
  o.type = "cuboid";
  scene.objects.push_back(o);
  scene.initial_poses = three_positions();
  scene.perturbation = {0.005, 0.004, 0.2};
  return scene;
}

TEST(FineTrialScene, PerturbsAroundTheNamedPoseByOrientationStratum) {
  const sim::Scene base = test_scene();
  TrialSpec spec;
  spec.object = "hexagon";
  spec.initial_name = "left";
  spec.orientation_index = 0;
  sim::Scene s = fine_trial_scene(base, spec);
  EXPECT_EQ(s.objects[0].type, "hexagon");
  EXPECT_DOUBLE_EQ(s.objects[0].x_m.lo, 0.265);
  EXPECT_DOUBLE_EQ(s.objects[0].x_m.hi, 0.275);
  EXPECT_DOUBLE_EQ(s.objects[0].y_m.lo, 0.066);
  EXPECT_DOUBLE_EQ(s.objects[0].y_m.hi, 0.074);
  EXPECT_DOUBLE_EQ(s.objects[0].theta_rad.lo, -0.2);
  EXPECT_DOUBLE_EQ(s.objects[0].theta_rad.hi, 0.0);
  spec.orientation_index = 1;
  s = fine_trial_scene(base, spec);
  EXPECT_DOUBLE_EQ(s.objects[0].theta_rad.lo, 0.0);
  EXPECT_DOUBLE_EQ(s.objects[0].theta_rad.hi, 0.2);
  spec.initial_name = "nowhere";
  EXPECT_THROW(fine_trial_scene(base, spec), sim::InputError);
  spec.initial_name = "left";
  spec.object = "teapot";
  EXPECT_THROW(fine_trial_scene(base, spec), sim::InputError);
}

TEST(PaperReference, TablesIIAndIIIAsPrinted) {
  const auto t2 = paper_table2({"cuboid", "teapot", "apple"});
  ASSERT_EQ(t2.size(), 2u);
  EXPECT_DOUBLE_EQ(t2[0].x_mm.mean, 1.3);
  EXPECT_DOUBLE_EQ(t2[0].theta_deg->std, 0.3);
  EXPECT_FALSE(t2[1].theta_deg.has_value());  // apple: N/A
  const auto t3 = paper_table3({"octagon", "can"});
  ASSERT_EQ(t3.size(), 2u);
  EXPECT_DOUBLE_EQ(t3[0].single->x_mm.mean, 7.1);
  EXPECT_DOUBLE_EQ(t3[0].multi->y_mm.mean, 4.7);
  EXPECT_DOUBLE_EQ(t3[0].multi->theta_deg->mean, 3.3);
  EXPECT_FALSE(t3[0].single->theta_deg.has_value());
  EXPECT_EQ(db::format_p_value(t3[0].x_test->p_two_sided), "0.0152");
  EXPECT_EQ(db::format_p_value(t3[1].x_test->p_two_sided), "< 0.0001");
  EXPECT_DOUBLE_EQ(t3[1].single->x_mm.mean, 10.0);
  const std::string note = paper_reference_note({"cuboid", "can", "teapot"});
  EXPECT_NE(note.find("simulation rows for cuboid"), std::string::npos);
  EXPECT_NE(note.find("real-world rows for can"), std::string::npos);
  EXPECT_NE(note.find("no paper numbers for teapot"), std::string::npos);
}

TEST(PortOverrides, SetsDeclaredPortsOnlyWhereAbsent) {
  bt::Factory factory;
  nodes::register_skills(factory, nullptr);
  const std::string xml = R"(<root BTCPP_format="4" main_tree_to_execute="T"><BehaviorTree ID="T"><Sequence>
      <CoarseReach/><PushStage1 target="1;2;3"/><Action ID="PushStage2" target="1;2;3"/>
      <PushStage3 target="1;2;3" tactile="geometric"/><Retract/></Sequence></BehaviorTree></root>)";
  const auto out =
      apply_port_overrides(xml, "t.xml", factory, {{"tactile", "learned"}, {"vision", "learned"}, {"nope", "x"}});
  EXPECT_EQ(out.applied, (std::vector<int>{2, 1, 0}));
  EXPECT_NE(out.xml.find(R"(<PushStage1 target="1;2;3" tactile="learned"/>)"), std::string::npos) << out.xml;
  EXPECT_NE(out.xml.find(R"(ID="PushStage2" target="1;2;3" tactile="learned")"), std::string::npos) << out.xml;
  EXPECT_NE(out.xml.find(R"(<PushStage3 target="1;2;3" tactile="geometric"/>)"), std::string::npos) << out.xml;
  EXPECT_NE(out.xml.find(R"(<CoarseReach vision="learned"/>)"), std::string::npos) << out.xml;
  // The result still loads.
  EXPECT_NO_THROW(factory.create_tree_from_text(out.xml, "t.xml"));
  EXPECT_THROW(apply_port_overrides("<root><unclosed>", "bad.xml", factory, {{"tactile", "x"}}), std::runtime_error);
}

}  // namespace
}  // namespace c2f::app::experiment
