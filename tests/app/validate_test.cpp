// `c2f validate`: every broken-tree kind gives exit 2 and a "file:line: message" on stderr.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_test_util.hpp"

namespace c2f::app::testing {
namespace {

struct BrokenTree {
  const char* label;
  std::string xml;
  int line;              // the line the message must name
  const char* contains;  // a word the message must contain
};

void expect_rejected(const TempDir& dir, const BrokenTree& broken) {
  const std::string path = dir.write(std::string(broken.label) + ".xml", broken.xml);
  const CommandResult r = run_c2f({"validate", path});
  EXPECT_EQ(r.exit_code, 2) << broken.label << "\n" << r.err;
  const std::string prefix = path + ":" + std::to_string(broken.line) + ":";
  EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << broken.label << ": expected prefix " << prefix << "\n got: " << r.err;
  EXPECT_NE(r.err.find(broken.contains), std::string::npos) << broken.label << ": no '" << broken.contains << "' in\n"
                                                            << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << broken.label << ": one message per error\n" << r.err;
}

TEST(Validate, EveryBrokenTreeKindNamesFileAndLine) {
  TempDir dir;
  const std::vector<BrokenTree> cases = {
      {"malformed", "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"Main\">\n    <Sequence>\n", 0, ""},
      {"unknown_node", main_tree("    <Sequence>\n      <AlwaysSucces/>\n    </Sequence>"), 4, "AlwaysSuccess"},
      {"unknown_attribute", main_tree("    <Repeat num_cycle=\"2\">\n      <AlwaysSuccess/>\n    </Repeat>"), 3,
       "num_cycles"},
      {"missing_port", main_tree("    <Repeat>\n      <AlwaysSuccess/>\n    </Repeat>"), 3, "num_cycles"},
      {"bad_literal", main_tree("    <Repeat num_cycles=\"two\">\n      <AlwaysSuccess/>\n    </Repeat>"), 3, "two"},
      {"decorator_two_children",
       main_tree("    <Inverter>\n      <AlwaysSuccess/>\n      <AlwaysSuccess/>\n    </Inverter>"), 3, "Inverter"},
      {"leaf_with_child", main_tree("    <AlwaysSuccess>\n      <AlwaysFailure/>\n    </AlwaysSuccess>"), 3,
       "AlwaysSuccess"},
      {"unknown_subtree", main_tree("    <SubTree ID=\"Nowhere\"/>"), 3, "Nowhere"},
      {"recursive_subtree", main_tree("    <SubTree ID=\"Main\"/>"), 3, "Main"},
      {"script_syntax", main_tree("    <Script code=\"a := (1 + \"/>"), 3, "code"},
      {"precondition_syntax", main_tree("    <AlwaysSuccess _skipIf=\"a ==\"/>"), 3, "_skipIf"},
      {"missing_main",
       "<root BTCPP_format=\"4\" main_tree_to_execute=\"Nope\">\n  <BehaviorTree ID=\"Main\">\n"
       "    <AlwaysSuccess/>\n  </BehaviorTree>\n</root>\n",
       1, "Nope"},
      {"duplicate_id",
       "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n  <BehaviorTree ID=\"Main\">\n"
       "    <AlwaysSuccess/>\n  </BehaviorTree>\n  <BehaviorTree ID=\"Main\">\n    <AlwaysSuccess/>\n"
       "  </BehaviorTree>\n</root>\n",
       5, "Main"},
      {"wrong_root", "<tree>\n  <BehaviorTree ID=\"Main\"/>\n</tree>\n", 1, "tree"},
      {"missing_include",
       "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n  <include path=\"absent.xml\"/>\n"
       "  <BehaviorTree ID=\"Main\">\n    <AlwaysSuccess/>\n  </BehaviorTree>\n</root>\n",
       2, "absent.xml"},
      {"type_clash",
       main_tree("    <Sequence>\n      <Repeat num_cycles=\"{k}\">\n        <AlwaysSuccess/>\n      </Repeat>\n"
                 "      <RunOnce then_skip=\"{k}\">\n        <AlwaysSuccess/>\n      </RunOnce>\n    </Sequence>"),
       7, "k"},
  };
  for (const BrokenTree& broken : cases) {
    if (std::string(broken.label) == "malformed") continue;  // checked below: the line is the parser's
    expect_rejected(dir, broken);
  }
}

TEST(Validate, MalformedAndEmptyFiles) {
  TempDir dir;
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"malformed.xml", "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"Main\">\n    <Sequence>\n"},
           {"empty.xml", ""},
           {"garbage.xml", "\x01\x02 not xml <<<"}}) {
    const std::string path = dir.write(name, text);
    const CommandResult r = run_c2f({"validate", path});
    EXPECT_EQ(r.exit_code, 2) << name << r.err;
    EXPECT_EQ(r.err.rfind(path + ":", 0), 0u) << name << ": " << r.err;
  }
  const CommandResult missing = run_c2f({"validate", (dir.path() / "absent.xml").string()});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("absent.xml:"), std::string::npos) << missing.err;
}

TEST(Validate, GoodFilesPassAndErrorsAreCountedPerFile) {
  TempDir dir;
  const std::string good = dir.write("good.xml", main_tree("    <Sequence>\n      <AlwaysSuccess/>\n    </Sequence>"));
  const std::string bad = dir.write("bad.xml", main_tree("    <Sequense/>"));
  CommandResult r = run_c2f({"validate", good});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("OK"), std::string::npos);
  r = run_c2f({"validate", good, bad, good});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind(bad + ":3:", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("Sequence"), std::string::npos) << "did-you-mean suggestion: " << r.err;
}

TEST(Validate, ScenesAndCataloguesGoToTheSimulatorLoader) {
  CommandResult r = run_c2f({"validate", std::string(C2F_SOURCE_DIR) + "/sim/objects.xml"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // A broken copy of a shipped scene, beside a copy of the catalogue it refers to.
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "scenes");
  std::filesystem::copy_file(std::string(C2F_SOURCE_DIR) + "/sim/objects.xml", dir.path() / "objects.xml");
  const std::string scene = (dir.path() / "scenes" / "scene.xml").string();
  {
    std::ifstream in(std::string(C2F_SOURCE_DIR) + "/sim/scenes/push_single.xml");
    std::stringstream text;
    text << in.rdbuf();
    std::string xml = text.str();
    const auto at = xml.find("<Scene");
    ASSERT_NE(at, std::string::npos);
    xml.insert(xml.find('>', at) + 1, "\n  <Bogus/>");
    std::ofstream(scene) << xml;
  }
  r = run_c2f({"validate", scene});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind(scene + ":", 0), 0u) << r.err;
}

TEST(Validate, ExampleTreesLoad) {
  const CommandResult r = run_c2f({"validate", std::string(C2F_SOURCE_DIR) + "/trees/examples/hello.xml"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
}  // namespace c2f::app::testing
