// Factory: custom node types and builders, custom port types, enums, manifests, the
// TreeNodesModel export, node paths / uids, and observer transitions.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include "bt/edit_distance.hpp"
#include "bt_test_util.hpp"

namespace c2f::bt {

struct Point {
  double x_m = 0.0;
  double y_m = 0.0;
};

template <>
struct StringConverter<Point> {
  static Point parse(std::string_view text) {
    const auto parts = split_semicolons(text);
    if (parts.size() != 2) throw ConversionError("expected \"x;y\", got '" + std::string(text) + "'");
    return {StringConverter<double>::parse(parts[0]), StringConverter<double>::parse(parts[1])};
  }
  static std::string to_string(const Point& p) {
    return StringConverter<double>::to_string(p.x_m) + ";" + StringConverter<double>::to_string(p.y_m);
  }
  static std::string type_name() { return "Point"; }
};

}  // namespace c2f::bt

namespace c2f::bt::testing {
namespace {

enum class Side { kLeft = 1, kRight = 2 };

/// Reads a Point and a Side, writes the point's x and a counter from an external object.
class Probe : public SyncActionNode {
 public:
  Probe(const std::string& name, const NodeConfig& config, int& counter)
      : SyncActionNode(name, config), counter_(counter) {}
  static PortsList provided_ports() {
    return {input_port<Point>("at", "where"), input_port<Side>("side", "kLeft", "which side"),
            output_port<double>("x", "the x coordinate"), output_port<int>("count")};
  }
  NodeStatus tick() override {
    const Point p = get_input<Point>("at");
    ++counter_;
    set_output("x", p.x_m);
    set_output("count", counter_);
    return get_input<Side>("side") == Side::kRight ? NodeStatus::kSuccess : NodeStatus::kFailure;
  }

 private:
  int& counter_;
};

class FactoryTest : public ::testing::Test {
 protected:
  FactoryTest() {
    factory.register_builder<Probe>("Probe", [this](const std::string& n, const NodeConfig& c) {
      return std::make_unique<Probe>(n, c, counter);
    });
    factory.register_enum<Side>("Side", {{"kLeft", Side::kLeft}, {"kRight", Side::kRight}});
  }
  Factory factory;
  int counter = 0;
};

TEST_F(FactoryTest, CustomNodeWithBuilderPortsAndEnum) {
  Harness h(tree_xml("<Sequence><Probe at=\"1.5;2\" side=\"kRight\" x=\"{px}\" count=\"{n}\"/>"
                     "<ScriptCondition code=\"n == 1 &amp;&amp; px == 1.5\"/></Sequence>"),
            &factory);
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(counter, 1);
  EXPECT_EQ(h.blackboard().get<double>("px"), 1.5);
}

TEST_F(FactoryTest, EnumDefaultAndScriptEnumerator) {
  Harness h(tree_xml("<Sequence><Script code=\"s := kRight\"/><Probe at=\"0;0\" side=\"{s}\"/></Sequence>"), &factory);
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  Harness g(tree_xml("<Probe at=\"0;0\"/>"), &factory);  // default kLeft
  EXPECT_EQ(g.tick(), NodeStatus::kFailure);
}

TEST_F(FactoryTest, BadCustomLiteralsAreLoadErrors) {
  try {
    Harness h(tree_xml("<Probe at=\"1;2;3\"/>"), &factory);
    ADD_FAILURE();
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("test.xml:3: node 'Probe' port 'at' (Point): bad value '1;2;3'"),
              std::string::npos)
        << e.what();
  }
  try {
    Harness h(tree_xml("<Probe at=\"1;2\" side=\"kUp\"/>"), &factory);
    ADD_FAILURE();
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("expected one of kLeft|kRight"), std::string::npos) << e.what();
  }
}

TEST_F(FactoryTest, DuplicateRegistrationThrows) {
  EXPECT_THROW(factory.register_node_type<AlwaysSuccessNode>("Sequence"), std::logic_error);
}

TEST_F(FactoryTest, ManifestsDescribePorts) {
  const NodeManifest* m = factory.manifest("Probe");
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->kind, NodeKind::kAction);
  EXPECT_FALSE(m->builtin);
  ASSERT_EQ(m->ports.count("side"), 1u);
  EXPECT_EQ(m->ports.at("side").default_value, "kLeft");
  EXPECT_EQ(m->ports.at("side").type.name(factory.enums().get()), "Side");
  EXPECT_EQ(m->ports.at("x").direction, PortDirection::kOutput);
  EXPECT_TRUE(m->ports.at("at").required());
  EXPECT_EQ(factory.manifest("Parallel")->ports.at("success_count").default_value, "-1");
  EXPECT_EQ(factory.manifest("IfThenElse")->max_children, 3u);
  EXPECT_EQ(factory.manifest("SubTree")->kind, NodeKind::kSubTree);
  for (const char* id : {"Sequence",
                         "SequenceWithMemory",
                         "ReactiveSequence",
                         "Fallback",
                         "ReactiveFallback",
                         "Parallel",
                         "ParallelAll",
                         "IfThenElse",
                         "WhileDoElse",
                         "Inverter",
                         "ForceSuccess",
                         "ForceFailure",
                         "Repeat",
                         "RetryUntilSuccessful",
                         "KeepRunningUntilFailure",
                         "Timeout",
                         "Delay",
                         "RunOnce",
                         "SubTree",
                         "AlwaysSuccess",
                         "AlwaysFailure",
                         "SetBlackboard",
                         "Sleep",
                         "Script",
                         "ScriptCondition",
                         "Scripted"}) {
    EXPECT_NE(factory.manifest(id), nullptr) << id;
  }
}

// The 43 types BT.CPP 4.10's BehaviorTreeFactory registers (bt_factory.cpp; SequenceStar under
// USE_V3_COMPATIBLE_NAMES), with their kinds, children and ports.
TEST_F(FactoryTest, RegistersEveryBehaviorTreeCpp410BuiltIn) {
  const std::vector<std::pair<const char*, NodeKind>> builtins = {{"Fallback", NodeKind::kControl},
                                                                  {"AsyncFallback", NodeKind::kControl},
                                                                  {"Sequence", NodeKind::kControl},
                                                                  {"AsyncSequence", NodeKind::kControl},
                                                                  {"SequenceWithMemory", NodeKind::kControl},
                                                                  {"SequenceStar", NodeKind::kControl},
                                                                  {"Parallel", NodeKind::kControl},
                                                                  {"ParallelAll", NodeKind::kControl},
                                                                  {"ReactiveSequence", NodeKind::kControl},
                                                                  {"ReactiveFallback", NodeKind::kControl},
                                                                  {"IfThenElse", NodeKind::kControl},
                                                                  {"WhileDoElse", NodeKind::kControl},
                                                                  {"TryCatch", NodeKind::kControl},
                                                                  {"Inverter", NodeKind::kDecorator},
                                                                  {"RetryUntilSuccessful", NodeKind::kDecorator},
                                                                  {"KeepRunningUntilFailure", NodeKind::kDecorator},
                                                                  {"Repeat", NodeKind::kDecorator},
                                                                  {"Timeout", NodeKind::kDecorator},
                                                                  {"Delay", NodeKind::kDecorator},
                                                                  {"RunOnce", NodeKind::kDecorator},
                                                                  {"ForceSuccess", NodeKind::kDecorator},
                                                                  {"ForceFailure", NodeKind::kDecorator},
                                                                  {"AlwaysSuccess", NodeKind::kAction},
                                                                  {"AlwaysFailure", NodeKind::kAction},
                                                                  {"Script", NodeKind::kAction},
                                                                  {"ScriptCondition", NodeKind::kCondition},
                                                                  {"SetBlackboard", NodeKind::kAction},
                                                                  {"Sleep", NodeKind::kAction},
                                                                  {"UnsetBlackboard", NodeKind::kAction},
                                                                  {"SubTree", NodeKind::kSubTree},
                                                                  {"Precondition", NodeKind::kDecorator},
                                                                  {"Switch2", NodeKind::kControl},
                                                                  {"Switch3", NodeKind::kControl},
                                                                  {"Switch4", NodeKind::kControl},
                                                                  {"Switch5", NodeKind::kControl},
                                                                  {"Switch6", NodeKind::kControl},
                                                                  {"LoopInt", NodeKind::kDecorator},
                                                                  {"LoopBool", NodeKind::kDecorator},
                                                                  {"LoopDouble", NodeKind::kDecorator},
                                                                  {"LoopString", NodeKind::kDecorator},
                                                                  {"WasEntryUpdated", NodeKind::kAction},
                                                                  {"SkipUnlessUpdated", NodeKind::kDecorator},
                                                                  {"WaitValueUpdate", NodeKind::kDecorator}};
  EXPECT_EQ(builtins.size(), 43u);
  for (const auto& [id, kind] : builtins) {
    const NodeManifest* m = factory.manifest(id);
    ASSERT_NE(m, nullptr) << id;
    EXPECT_TRUE(m->builtin) << id;
    EXPECT_EQ(m->kind, kind) << id;
  }
  std::size_t builtin_count = 0;
  for (const auto& [id, m] : factory.manifests()) builtin_count += m.builtin ? 1 : 0;
  EXPECT_EQ(builtin_count, 44u);  // and c2f's Scripted testing leaf
  EXPECT_EQ(factory.manifest("TryCatch")->min_children, 2u);
  EXPECT_EQ(factory.manifest("TryCatch")->ports.at("catch_on_halt").default_value, "false");
  EXPECT_EQ(factory.manifest("Switch4")->min_children, 5u);
  EXPECT_EQ(factory.manifest("Switch4")->max_children, 5u);
  EXPECT_EQ(factory.manifest("Switch4")->ports.size(), 5u);  // variable, case_1..case_4
  EXPECT_EQ(factory.manifest("Precondition")->ports.at("else").default_value, "FAILURE");
  EXPECT_EQ(factory.manifest("LoopInt")->ports.at("if_empty").default_value, "SUCCESS");
  EXPECT_EQ(factory.manifest("LoopInt")->ports.at("queue").direction, PortDirection::kInOut);
  EXPECT_EQ(factory.manifest("LoopDouble")->ports.at("value").type.name(), "double");
  EXPECT_EQ(factory.manifest("LoopString")->ports.at("value").direction, PortDirection::kOutput);
  EXPECT_TRUE(factory.manifest("WasEntryUpdated")->ports.at("entry").required());
  EXPECT_TRUE(factory.manifest("UnsetBlackboard")->ports.at("key").required());
}

TEST_F(FactoryTest, TreeNodesModelIsAValidGroot2Document) {
  const std::string xml = tree_nodes_model_xml(factory);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(xml.c_str()), tinyxml2::XML_SUCCESS) << xml;
  const tinyxml2::XMLElement* root = doc.RootElement();
  ASSERT_STREQ(root->Name(), "root");
  EXPECT_STREQ(root->Attribute("BTCPP_format"), "4");
  const tinyxml2::XMLElement* action = root->FirstChildElement("TreeNodesModel")->FirstChildElement("Action");
  ASSERT_NE(action, nullptr);
  EXPECT_STREQ(action->Attribute("ID"), "Probe");
  EXPECT_EQ(root->FirstChildElement("TreeNodesModel")->FirstChildElement("Control"), nullptr);  // built-ins omitted
  int inputs = 0;
  for (auto* p = action->FirstChildElement("input_port"); p != nullptr; p = p->NextSiblingElement("input_port"))
    ++inputs;
  EXPECT_EQ(inputs, 2);
  const std::string all = tree_nodes_model_xml(factory, true);
  EXPECT_NE(all.find("ID=\"ReactiveSequence\""), std::string::npos);
  for (const char* id : {"AsyncSequence", "AsyncFallback", "SequenceStar", "TryCatch", "Precondition",
                         "UnsetBlackboard", "Switch2", "Switch6", "LoopInt", "LoopBool", "LoopDouble", "LoopString",
                         "WasEntryUpdated", "SkipUnlessUpdated", "WaitValueUpdate"}) {
    EXPECT_NE(all.find("ID=\"" + std::string(id) + "\""), std::string::npos) << id;
  }
  // The exported model is itself accepted by the loader.
  Harness h(all.substr(0, all.rfind("</root>")) + "<BehaviorTree ID=\"T\"><AlwaysSuccess/></BehaviorTree></root>",
            &factory);
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
}

TEST(Paths, NamesTypeIdsAndSiblingSuffixes) {
  Harness h(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main">
      <Sequence>
        <AlwaysSuccess/><AlwaysSuccess/>
        <Fallback name="f"><AlwaysFailure/><SubTree ID="Sub"/></Fallback>
        <SubTree ID="Sub"/><SubTree ID="Sub" name="third"/>
      </Sequence>
    </BehaviorTree>
    <BehaviorTree ID="Sub"><Inverter><AlwaysFailure/></Inverter></BehaviorTree>
  </root>)");
  std::vector<std::string> paths;
  std::vector<int> uids;
  for (TreeNode* n : h.tree().nodes()) {
    paths.push_back(n->path());
    uids.push_back(n->uid());
  }
  EXPECT_EQ(paths,
            (std::vector<std::string>{"Main/Sequence", "Main/Sequence/AlwaysSuccess#1", "Main/Sequence/AlwaysSuccess#2",
                                      "Main/Sequence/f", "Main/Sequence/f/AlwaysFailure", "Main/Sequence/f/Sub",
                                      "Main/Sequence/f/Sub/Inverter", "Main/Sequence/f/Sub/Inverter/AlwaysFailure",
                                      "Main/Sequence/Sub", "Main/Sequence/Sub/Inverter",
                                      "Main/Sequence/Sub/Inverter/AlwaysFailure", "Main/Sequence/third",
                                      "Main/Sequence/third/Inverter", "Main/Sequence/third/Inverter/AlwaysFailure"}));
  for (std::size_t i = 0; i < uids.size(); ++i) EXPECT_EQ(uids[i], static_cast<int>(i + 1));
  EXPECT_EQ(h.tree().find_node("Main/Sequence/third")->kind(), NodeKind::kSubTree);
  EXPECT_EQ(h.tree().main_tree_id(), "Main");
}

TEST(Observers, TransitionCarriesTimeUidPathAndType) {
  Harness h(tree_xml("<Sequence><Sleep msec=\"20\"/></Sequence>"));
  auto rec = std::make_shared<Recorder>();
  h.tree().add_observer(rec);
  EXPECT_EQ(h.run().status, NodeStatus::kSuccess);
  ASSERT_FALSE(rec->transitions.empty());
  const Transition& last = rec->transitions.back();
  EXPECT_EQ(last.path, "T/Sequence");
  EXPECT_EQ(last.type_id, "Sequence");
  EXPECT_EQ(last.uid, 1);
  EXPECT_EQ(last.previous, NodeStatus::kSuccess);
  EXPECT_EQ(last.current, NodeStatus::kIdle);
  EXPECT_DOUBLE_EQ(last.time_s, 0.020);
  h.tree().remove_observer(rec.get());
  h.run();
  EXPECT_EQ(rec->transitions.back().time_s, 0.020);
}

TEST(NodeStatusNames, RoundTrip) {
  for (NodeStatus s :
       {NodeStatus::kIdle, NodeStatus::kRunning, NodeStatus::kSuccess, NodeStatus::kFailure, NodeStatus::kSkipped}) {
    EXPECT_EQ(parse_node_status(to_string(s)), s);
  }
  EXPECT_EQ(to_string(NodeStatus::kSkipped), "SKIPPED");
  EXPECT_EQ(parse_node_status("done"), std::nullopt);
}

TEST(EditDistance, Suggestions) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(closest_name("PushStag1", {"PushStage1", "PushStage2", "Retract"}), "PushStage1");
  EXPECT_EQ(closest_name("Zzzzzz", {"Sequence"}), std::nullopt);
}

}  // namespace
}  // namespace c2f::bt::testing
