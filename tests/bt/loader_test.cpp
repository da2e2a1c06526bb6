// The loader: one test per load-error kind, each checking the message names file:line; plus
// includes, compact/explicit forms and TreeNodesModel acceptance.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "bt_test_util.hpp"

namespace c2f::bt::testing {
namespace {

namespace fs = std::filesystem;

class LoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("c2f_bt_loader_" + std::to_string(::getpid())) / info->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    fs::remove_all(dir_);
    std::error_code ec;
    fs::remove(dir_.parent_path(), ec);  // the per-process folder, once empty
  }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }

  /// Loads `file` and returns the LoadError's what(); fails the test when it loads.
  std::string error_of(const fs::path& file) {
    Factory factory;
    try {
      factory.create_tree_from_file(file);
    } catch (const LoadError& e) {
      return e.what();
    }
    ADD_FAILURE() << file << " loaded without error";
    return "";
  }

  /// Expects "<file>:<line>: " at the start and `fragment` in the message.
  void expect_error(const std::string& name, const std::string& text, int line, const std::string& fragment) {
    const fs::path p = write(name, text);
    const std::string what = error_of(p);
    const std::string prefix = p.string() + ":" + std::to_string(line) + ": ";
    EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }

  fs::path dir_;
};

std::string doc(const std::string& body) {
  // Line 1: <root>, line 2: <BehaviorTree>, body from line 3.
  return "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\">\n<BehaviorTree ID=\"T\">\n" + body +
         "\n</BehaviorTree>\n</root>\n";
}

TEST_F(LoaderTest, MalformedXml) {
  // tinyxml2 reports the line of the element left unclosed.
  expect_error("bad.xml", "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"T\">\n<Sequence>\n</BehaviorTree>\n</root>\n",
               3, "malformed XML");
}

// tinyxml2's own words ("Error=XML_ERROR_PARSING_ELEMENT ErrorID=6 (0x6) Line number=11") are
// translated; the line is the message's, once.
TEST_F(LoaderTest, MalformedXmlIsSaidInWords) {
  const struct {
    const char* text;
    int line;
    const char* words;
  } cases[] = {
      {"<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"T\">\n<Sequence>\n", 3, "truncated"},
      {"<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"T\">\n<Sleep msec=500/>\n</BehaviorTree>\n</root>\n", 3,
       "malformed attribute in <Sleep> (values must be quoted"},
      {"<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"T\">\n<Sequence></Fallback>\n</BehaviorTree>\n</root>\n", 3,
       "closing tag does not match <Sequence>"},
      {"<root BTCPP_format=\"4\">\n<!-- open\n</root>\n", 2, "unterminated comment"},
  };
  for (const auto& c : cases) {
    const fs::path p = write("bad.xml", c.text);
    const std::string what = error_of(p);
    EXPECT_EQ(what.rfind(p.string() + ":" + std::to_string(c.line) + ": malformed XML: ", 0), 0u) << what;
    EXPECT_NE(what.find(c.words), std::string::npos) << what;
    EXPECT_EQ(what.find("ErrorID"), std::string::npos) << what;
    EXPECT_EQ(what.find("XML_ERROR"), std::string::npos) << what;
  }
}

TEST_F(LoaderTest, EmptyFile) { expect_error("empty.xml", "  \n", 1, "file is empty"); }

TEST_F(LoaderTest, UnreadableFile) {
  const std::string what = error_of(dir_ / "does_not_exist.xml");
  EXPECT_EQ(what, (dir_ / "does_not_exist.xml").string() + ": No such file");
  EXPECT_EQ(error_of(dir_), dir_.string() + ": is a directory, not a tree file");
}

TEST_F(LoaderTest, WrongRoot) { expect_error("r.xml", "<tree>\n</tree>\n", 1, "root element is <tree>"); }

TEST_F(LoaderTest, WrongFormat) {
  expect_error("f.xml", "<root BTCPP_format=\"3\"><BehaviorTree ID=\"T\"><AlwaysSuccess/></BehaviorTree></root>", 1,
               "BTCPP_format=\"3\" is not supported");
}

TEST_F(LoaderTest, UnknownNodeSuggestsClosest) {
  expect_error("u.xml", doc("<Sequence>\n<Sequnce/>\n</Sequence>"), 4,
               "unknown node 'Sequnce'; did you mean 'Sequence'?");
}

TEST_F(LoaderTest, UnknownAttributeSuggestsPort) {
  expect_error("a.xml", doc("<Sleep msec=\"1\" mesc=\"2\"/>"), 3,
               "node 'Sleep' has no port 'mesc'; did you mean 'msec'?");
}

TEST_F(LoaderTest, MissingRequiredPort) {
  expect_error("m.xml", doc("<Sequence>\n<Sleep name=\"nap\"/>\n</Sequence>"), 4,
               "node 'nap' (Sleep): missing required port 'msec'");
}

TEST_F(LoaderTest, BadLiteral) {
  expect_error("l.xml", doc("<Repeat num_cycles=\"three\">\n<AlwaysSuccess/>\n</Repeat>"), 3,
               "port 'num_cycles' (int): bad value 'three'");
  expect_error("l2.xml", doc("<Sleep msec=\"-5\"/>"), 3, "bad value '-5'");
  expect_error("l3.xml", doc("<RunOnce then_skip=\"maybe\"><AlwaysSuccess/></RunOnce>"), 3, "bad value 'maybe'");
}

TEST_F(LoaderTest, TypeClashBetweenPortsSharingAKey) {
  expect_error("t.xml",
               doc("<Sequence>\n<Sleep msec=\"{t}\"/>\n<Repeat num_cycles=\"{t}\">\n<AlwaysSuccess/>\n</Repeat>\n"
                   "</Sequence>"),
               5, "type clash on blackboard key 't'");
}

TEST_F(LoaderTest, TypeClashAcrossSubTreeRemapping) {
  expect_error(
      "t2.xml",
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\">\n"
      "<BehaviorTree ID=\"T\"><Sequence><Sleep msec=\"{x}\"/><SubTree ID=\"S\" n=\"{x}\"/></Sequence></BehaviorTree>\n"
      "<BehaviorTree ID=\"S\">\n<Repeat num_cycles=\"{n}\"><AlwaysSuccess/></Repeat>\n</BehaviorTree>\n</root>",
      4, "type clash");
}

TEST_F(LoaderTest, MalformedSubTreePortValueNamesTheSubTreeLine) {
  // The value is written on the SubTree element (line 3); the port that cannot take it is two
  // levels down (line 7). The error points at where the value was written.
  expect_error("sub_value.xml",
               "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\">\n"
               "<BehaviorTree ID=\"T\">\n"
               "<SubTree ID=\"S\" speed=\"abc\"/>\n"
               "</BehaviorTree>\n"
               "<BehaviorTree ID=\"S\"><SubTree ID=\"U\" cycles=\"{speed}\"/></BehaviorTree>\n"
               "<BehaviorTree ID=\"U\">\n"
               "<Repeat num_cycles=\"{cycles}\"><AlwaysSuccess/></Repeat>\n"
               "</BehaviorTree>\n</root>",
               3, "SubTree 'S' port 'speed': bad value 'abc' for node 'Repeat' port 'num_cycles' (int)");
}

TEST_F(LoaderTest, UnknownSubtree) {
  expect_error("s.xml", doc("<Sequence>\n<SubTree ID=\"Nope\"/>\n</Sequence>"), 4, "unknown subtree 'Nope'");
}

TEST_F(LoaderTest, SubTreeModelPortWithoutDefaultMustBeRemapped) {
  expect_error("model.xml",
               "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\">\n"
               "<TreeNodesModel><SubTree ID=\"S\"><input_port name=\"goal\"/></SubTree></TreeNodesModel>\n"
               "<BehaviorTree ID=\"T\">\n<SubTree ID=\"S\"/>\n</BehaviorTree>\n"
               "<BehaviorTree ID=\"S\"><AlwaysSuccess/></BehaviorTree>\n</root>",
               4, "SubTree 'S': missing required port 'goal'");
}

TEST_F(LoaderTest, RecursiveSubtree) {
  expect_error("rec.xml",
               "<root BTCPP_format=\"4\" main_tree_to_execute=\"A\">\n"
               "<BehaviorTree ID=\"A\"><SubTree ID=\"B\"/></BehaviorTree>\n"
               "<BehaviorTree ID=\"B\">\n<Sequence>\n<SubTree ID=\"A\"/>\n</Sequence>\n</BehaviorTree>\n</root>",
               5, "recursive subtree: A -> B -> A");
}

TEST_F(LoaderTest, DuplicateTreeId) {
  expect_error("d.xml",
               "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"T\"><AlwaysSuccess/></BehaviorTree>\n"
               "<BehaviorTree ID=\"T\"><AlwaysFailure/></BehaviorTree>\n</root>",
               3, "duplicate BehaviorTree ID 'T'");
}

TEST_F(LoaderTest, MissingMainTree) {
  expect_error("mm.xml",
               "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>\n"
               "<BehaviorTree ID=\"B\"><AlwaysSuccess/></BehaviorTree>\n</root>",
               1, "no main_tree_to_execute");
  expect_error("none.xml", "<root BTCPP_format=\"4\">\n</root>", 1, "no <BehaviorTree> defined");
}

TEST_F(LoaderTest, MisnamedMainTree) {
  expect_error("mn.xml",
               "<root BTCPP_format=\"4\" main_tree_to_execute=\"Mian\">\n"
               "<BehaviorTree ID=\"Main\"><AlwaysSuccess/></BehaviorTree>\n</root>",
               1, "main_tree_to_execute='Mian' names no BehaviorTree; did you mean 'Main'?");
}

TEST_F(LoaderTest, MissingInclude) {
  expect_error("inc.xml",
               "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\">\n<include path=\"nothere.xml\"/>\n"
               "<BehaviorTree ID=\"T\"><AlwaysSuccess/></BehaviorTree>\n</root>",
               2, "included file 'nothere.xml' not found");
}

TEST_F(LoaderTest, IncludeCycleIsAnErrorNotAHang) {
  write("b.xml", "<root BTCPP_format=\"4\">\n<include path=\"a.xml\"/>\n</root>");
  write("a.xml",
        "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\">\n<include path=\"b.xml\"/>\n"
        "<BehaviorTree ID=\"T\"><AlwaysSuccess/></BehaviorTree>\n</root>");
  // b.xml (line 2) includes a.xml, which is still being loaded.
  const std::string what = error_of(dir_ / "a.xml");
  EXPECT_EQ(what.rfind((dir_ / "b.xml").string() + ":2: include cycle", 0), 0u) << what;
  // A file including itself.
  expect_error("self.xml", "<root BTCPP_format=\"4\">\n<include path=\"self.xml\"/>\n</root>", 2, "include cycle");
}

TEST_F(LoaderTest, IncludeIsRelativeToTheIncludingFile) {
  write("lib/sub/leaf.xml",
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Leaf\"><AlwaysSuccess/></BehaviorTree></root>");
  write("lib/mid.xml",
        "<root BTCPP_format=\"4\"><include path=\"sub/leaf.xml\"/>"
        "<BehaviorTree ID=\"Mid\"><SubTree ID=\"Leaf\"/></BehaviorTree></root>");
  const fs::path top = write("top.xml",
                             "<root BTCPP_format=\"4\" main_tree_to_execute=\"Top\"><include path=\"lib/mid.xml\"/>"
                             "<BehaviorTree ID=\"Top\"><SubTree ID=\"Mid\"/></BehaviorTree></root>");
  Factory factory;
  factory.set_clock(std::make_shared<ManualClock>());
  Tree tree = factory.create_tree_from_file(top);
  EXPECT_EQ(tree.tick_once(), NodeStatus::kSuccess);
  EXPECT_NE(tree.find_node("Top/Mid/Leaf/AlwaysSuccess"), nullptr);
}

TEST_F(LoaderTest, ErrorInIncludedFileNamesThatFile) {
  write("inner.xml", "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"In\">\n<Bogus/>\n</BehaviorTree>\n</root>");
  const fs::path top = write("outer.xml",
                             "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\"><include path=\"inner.xml\"/>"
                             "<BehaviorTree ID=\"T\"><SubTree ID=\"In\"/></BehaviorTree></root>");
  const std::string what = error_of(top);
  EXPECT_NE(what.find((dir_ / "inner.xml").string() + ":3: unknown node 'Bogus'"), std::string::npos) << what;
}

TEST_F(LoaderTest, WrongNumberOfChildren) {
  expect_error("c1.xml", doc("<Inverter>\n<AlwaysSuccess/>\n<AlwaysSuccess/>\n</Inverter>"), 3,
               "Decorator node 'Inverter' must have exactly 1 child; it has 2");
  expect_error("c2.xml", doc("<AlwaysSuccess>\n<AlwaysFailure/>\n</AlwaysSuccess>"), 3,
               "Action node 'AlwaysSuccess' must not have children; it has 1");
  expect_error("c3.xml", doc("<IfThenElse>\n<AlwaysSuccess/>\n</IfThenElse>"), 3, "needs 2 to 3 children; it has 1");
  expect_error("c4.xml", doc("<Sequence/>"), 3, "needs at least 1 child; it has 0");
  expect_error("c5.xml",
               "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"T\">\n<AlwaysSuccess/><AlwaysSuccess/>\n"
               "</BehaviorTree>\n</root>",
               2, "must have exactly one root node; it has 2");
}

TEST_F(LoaderTest, ScriptSyntaxErrors) {
  expect_error("s1.xml", doc("<Script code=\"x := := 1\"/>"), 3, "port 'code': script syntax error");
  expect_error("s2.xml", doc("<ScriptCondition code=\"(1 + \"/>"), 3, "script syntax error");
  expect_error("s3.xml", doc("<Sequence>\n<AlwaysSuccess _skipIf=\"a ==\"/>\n</Sequence>"), 4,
               "attribute '_skipIf': script syntax error");
}

TEST_F(LoaderTest, OutputPortLiteral) {
  Factory factory;
  struct Out : SyncActionNode {
    using SyncActionNode::SyncActionNode;
    static PortsList provided_ports() { return {output_port<int>("result")}; }
    NodeStatus tick() override { return NodeStatus::kSuccess; }
  };
  factory.register_node_type<Out>("Out");
  const fs::path p = write("o.xml", doc("<Out result=\"5\"/>"));
  try {
    factory.create_tree_from_file(p);
    ADD_FAILURE();
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find(":3: node 'Out': output port 'result' must be a blackboard key"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(LoaderTest, ExplicitAndCompactFormsAndTreeNodesModel) {
  const fs::path p = write("forms.xml", R"(<root BTCPP_format="4" main_tree_to_execute="T">
  <TreeNodesModel>
    <SubTree ID="S"><input_port name="n" default="2"/></SubTree>
    <Action ID="SomethingElse"/>
  </TreeNodesModel>
  <BehaviorTree ID="T">
    <Control ID="Sequence" name="main">
      <Action ID="AlwaysSuccess"/>
      <Condition ID="ScriptCondition" code="true"/>
      <Decorator ID="Inverter"><AlwaysFailure/></Decorator>
      <SubTree ID="S"/>
    </Control>
  </BehaviorTree>
  <BehaviorTree ID="S"><Repeat num_cycles="{n}"><AlwaysSuccess/></Repeat></BehaviorTree>
</root>)");
  Factory factory;
  factory.set_clock(std::make_shared<ManualClock>());
  Tree tree = factory.create_tree_from_file(p);
  // n = 2 from the model's default: Repeat yields once between its two synchronous cycles.
  EXPECT_EQ(tree.tick_once(), NodeStatus::kRunning);
  EXPECT_EQ(tree.tick_once(), NodeStatus::kSuccess);
  EXPECT_EQ(tree.root_node().path(), "T/main");
  EXPECT_NE(tree.find_node("T/main/S/Repeat"), nullptr);
}

TEST_F(LoaderTest, TooManyNodesIsAnErrorNotAHang) {
  // 6 levels of 10 subtree instances each would be 10^6 nodes.
  std::string xml = "<root BTCPP_format=\"4\" main_tree_to_execute=\"L0\">\n";
  for (int level = 0; level < 6; ++level) {
    xml += "<BehaviorTree ID=\"L" + std::to_string(level) + "\"><Sequence>";
    for (int i = 0; i < 10; ++i) xml += "<SubTree ID=\"L" + std::to_string(level + 1) + "\"/>";
    xml += "</Sequence></BehaviorTree>\n";
  }
  xml += "<BehaviorTree ID=\"L6\"><AlwaysSuccess/></BehaviorTree>\n</root>";
  const std::string what = error_of(write("big.xml", xml));
  EXPECT_NE(what.find("more than 65535 nodes"), std::string::npos) << what;
}

}  // namespace
}  // namespace c2f::bt::testing
