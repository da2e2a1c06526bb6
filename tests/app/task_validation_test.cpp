// `c2f validate TREE --scene SCENE` and `c2f run` check a task before anything moves (issue 14):
// the three mistakes of the issue (an object off the table, a SubTree key the scene never sets,
// a target inside the 170 mm inner reach) give exit 2 with file:line, the element, the object and
// the fix, from both commands, and `c2f run` then writes no database and runs no simulation.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_test_util.hpp"

namespace c2f::app::testing {
namespace {

/// A two-object scene (a long box and a can) with `objects` lines and `targets` lines.
std::string scene_xml(const std::string& objects, const std::string& targets) {
  return std::string("<?xml version=\"1.0\"?>\n<Scene name=\"t\" seed=\"1\">\n  <Catalogue path=\"") + C2F_SOURCE_DIR +
         "/sim/objects.xml\"/>\n"
         "  <Table x_min_mm=\"40\" x_max_mm=\"520\" y_min_mm=\"-260\" y_max_mm=\"260\"/>\n" +
         objects + targets + "</Scene>\n";
}

const char* kObjects =
    "  <Object name=\"box\" type=\"long_box\" x_mm=\"260\" y_mm=\"-80\" theta_deg=\"0\"/>\n"
    "  <Object name=\"can\" type=\"can\" x_mm=\"260\" y_mm=\"80\" theta_deg=\"0\"/>\n";
const char* kTargets =
    "  <Target name=\"box_target\" pose=\"360;-80;0\"/>\n  <Target name=\"can_target\" pose=\"360;80;0\"/>\n";

/// Two PushObject subtrees (lines 4 and 5), the can's goal mapped to `can_goal`.
std::string tree_xml(const std::string& can_goal = "{can_target}") {
  return "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
         "  <BehaviorTree ID=\"Main\">\n"
         "    <Sequence>\n"
         "      <SubTree ID=\"PushObject\" name=\"PushBox\" near=\"260;-80\" look=\"250;-80;250;0\" "
         "goal=\"{box_target}\"/>\n"
         "      <SubTree ID=\"PushObject\" name=\"PushCan\" near=\"260;80\" look=\"250;80;250;0\" goal=\"" +
         can_goal +
         "\"/>\n"
         "    </Sequence>\n"
         "  </BehaviorTree>\n"
         "  <BehaviorTree ID=\"PushObject\">\n"
         "    <Sequence>\n"
         "      <CoarseReach near=\"{near}\" look_from=\"{look}\" object_pose=\"{object_pose}\" "
         "object_size=\"{object_size}\"/>\n"
         "      <InitialPushPose object_pose=\"{object_pose}\" object_size=\"{object_size}\" target=\"{goal}\"/>\n"
         "      <SingleStagePush target=\"{goal}\"/>\n"
         "    </Sequence>\n"
         "  </BehaviorTree>\n"
         "</root>\n";
}

struct Mistake {
  const char* label;
  std::string scene;
  std::string tree;
  std::string where;     // "scene:4" or "tree:5": the file and line the message must name
  std::string contains;  // the problem
  std::string fix;       // a word of the fix
};

void expect_refused_before_moving(const TempDir& dir, const Mistake& m) {
  const std::string scene = dir.write(std::string(m.label) + "_scene.xml", m.scene);
  const std::string tree = dir.write(std::string(m.label) + "_tree.xml", m.tree);
  const std::string file = m.where.substr(0, m.where.find(':')) == "scene" ? scene : tree;
  const std::string prefix = file + ":" + m.where.substr(m.where.find(':') + 1) + ":";
  const CommandResult v = run_c2f({"validate", tree, "--scene", scene});
  EXPECT_EQ(v.exit_code, 2) << m.label << "\n" << v.out << v.err;
  EXPECT_NE(v.err.find(prefix), std::string::npos) << m.label << ": no " << prefix << " in\n" << v.err;
  EXPECT_NE(v.err.find(m.contains), std::string::npos) << m.label << ": no '" << m.contains << "' in\n" << v.err;
  EXPECT_NE(v.err.find("fix: "), std::string::npos) << v.err;
  EXPECT_NE(v.err.find(m.fix), std::string::npos) << m.label << ": no '" << m.fix << "' in\n" << v.err;

  const std::string db = (dir.path() / (std::string(m.label) + ".db")).string();
  const CommandResult r = run_c2f({"run", tree, "--scene", scene, "--db", db});
  EXPECT_EQ(r.exit_code, 2) << m.label << "\n" << r.out << r.err;
  EXPECT_NE(r.err.find(prefix), std::string::npos) << m.label << "\n" << r.err;
  EXPECT_NE(r.err.find(m.contains), std::string::npos) << m.label << "\n" << r.err;
  EXPECT_FALSE(std::filesystem::exists(db)) << m.label << ": the run wrote a database";
  EXPECT_EQ(r.out.find("ticks"), std::string::npos) << m.label << ": the run ticked the tree\n" << r.out;
}

TEST(ValidateTask, TheIssuesThreeMistakesAreRefusedBeforeTheArmMoves) {
  TempDir dir;
  const std::string off_table =
      "  <Object name=\"box\" type=\"long_box\" x_mm=\"260\" y_mm=\"-80\" theta_deg=\"0\"/>\n"
      "  <Object name=\"can\" type=\"can\" x_mm=\"260\" y_mm=\"400\" theta_deg=\"0\"/>\n";
  const std::string inner_reach =
      "  <Target name=\"box_target\" pose=\"360;-80;0\"/>\n  <Target name=\"can_target\" pose=\"120;60;0\"/>\n";
  const Mistake cases[] = {
      {"off_table", scene_xml(off_table, kTargets), tree_xml(), "scene:6", "object 'can' lies off the table", "y"},
      {"unset_key", scene_xml(kObjects, kTargets), tree_xml("{can_goal}"), "tree:5",
       "the blackboard key 'can_goal' is never set", "--set can_goal="},
      {"inner_reach", scene_xml(kObjects, inner_reach), tree_xml(), "tree:11", "inside the arm's 170 mm inner reach",
       "farther from the base"},
  };
  for (const Mistake& m : cases) expect_refused_before_moving(dir, m);
}

TEST(ValidateTask, AGoodPairIsOkAndSceneTargetsCountAsSetKeys) {
  TempDir dir;
  const std::string scene = dir.write("s.xml", scene_xml(kObjects, kTargets));
  const std::string tree = dir.write("t.xml", tree_xml());
  const CommandResult v = run_c2f({"validate", tree, "--scene", scene});
  EXPECT_EQ(v.exit_code, 0) << v.err;
  EXPECT_NE(v.out.find("OK"), std::string::npos) << v.out;
  // Without the targets the keys are unset, at the SubTree lines that map them.
  const std::string bare = dir.write("bare.xml", scene_xml(kObjects, ""));
  const CommandResult b = run_c2f({"validate", tree, "--scene", bare});
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_NE(b.err.find(tree + ":4:"), std::string::npos) << b.err;
  EXPECT_NE(b.err.find("'box_target'"), std::string::npos) << b.err;
  // --set supplies them.
  const CommandResult s =
      run_c2f({"validate", tree, "--scene", bare, "--set", "box_target=360;-80;0", "--set", "can_target=360;80;0"});
  EXPECT_EQ(s.exit_code, 0) << s.err;
}

TEST(ValidateTask, OverlappingObjectsAndAnObjectOutOfReachAreNamed) {
  TempDir dir;
  const std::string objects =
      "  <Object name=\"box\" type=\"long_box\" x_mm=\"260\" y_mm=\"-20\" theta_deg=\"90\"/>\n"
      "  <Object name=\"can\" type=\"can\" x_mm=\"260\" y_mm=\"10\" theta_deg=\"0\"/>\n"
      "  <Object name=\"jar\" type=\"glass_jar\" x_mm=\"100\" y_mm=\"0\" theta_deg=\"0\"/>\n";
  const std::string scene = dir.write("s.xml", scene_xml(objects, kTargets));
  const CommandResult v = run_c2f({"validate", dir.write("t.xml", tree_xml()), "--scene", scene});
  EXPECT_EQ(v.exit_code, 2);
  EXPECT_NE(v.err.find(scene + ":5:"), std::string::npos) << v.err;
  EXPECT_NE(v.err.find("overlaps object 'can'"), std::string::npos) << v.err;
  EXPECT_NE(v.err.find(scene + ":7:"), std::string::npos) << v.err;
  EXPECT_NE(v.err.find("inside the arm's 170 mm inner reach"), std::string::npos) << v.err;
}

TEST(RunBackend, ASceneMeansSimAndRobotSkillsWithoutABackendAreRefused) {
  TempDir dir;
  const std::string tree = dir.write("t.xml", tree_xml());
  CommandResult r = run_c2f({"run", tree});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("add --scene SCENE.xml"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line\n" << r.err;
  r = run_c2f({"run", tree, "--backend", "none"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("CoarseReach"), std::string::npos) << r.err;
  const std::string scene = dir.write("s.xml", scene_xml(kObjects, kTargets));
  r = run_c2f({"run", tree, "--scene", scene, "--backend", "none"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("a scene implies --backend sim"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace c2f::app::testing
