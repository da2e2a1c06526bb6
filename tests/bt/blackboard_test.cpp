// Blackboard: typed entries, type locking, conversions, scopes, remapping, _autoremap, {@key}.
#include <gtest/gtest.h>

#include "bt_test_util.hpp"

namespace c2f::bt::testing {
namespace {

TEST(Blackboard, SetGetAndMissing) {
  auto bb = Blackboard::create();
  bb->set<int>("a", 5);
  EXPECT_EQ(bb->get<int>("a"), 5);
  EXPECT_EQ(bb->get<int>("nope"), std::nullopt);
  EXPECT_EQ(bb->get<double>("a"), 5.0);  // safe numeric conversion on read
}

TEST(Blackboard, TypeLocksOnFirstWrite) {
  auto bb = Blackboard::create();
  bb->set<int>("a", 5);
  EXPECT_THROW(bb->set<std::vector<double>>("a", {1.0}), BlackboardError);
  EXPECT_THROW(bb->set<std::string>("a", "abc"), BlackboardError);  // text must parse as int
  bb->set<std::string>("a", "12");
  EXPECT_EQ(bb->get<int>("a"), 12);
  EXPECT_THROW(bb->set<double>("a", 2.5), BlackboardError);  // not a safe cast to int
  bb->set<double>("a", 3.0);                                 // exact: allowed
  EXPECT_EQ(bb->get<int>("a"), 3);
  EXPECT_THROW(bb->set<int>("u", -1); bb->get<unsigned>("u"), BlackboardError);
}

TEST(Blackboard, SetFromStringStaysUntypedUntilATypedWrite) {
  auto bb = Blackboard::create();
  bb->set_from_string("x", "2.5");
  EXPECT_EQ(bb->get<double>("x"), 2.5);
  EXPECT_EQ(bb->get<std::string>("x"), "2.5");
  EXPECT_THROW(bb->get<int>("x"), BlackboardError);
  bb->set<double>("x", 4.0);
  EXPECT_THROW(bb->set_from_string("x", "four"), BlackboardError);
}

TEST(Blackboard, DeclareLocksAndDetectsClash) {
  auto bb = Blackboard::create();
  bb->declare("k", TypeInfo::of<double>());
  EXPECT_THROW(bb->declare("k", TypeInfo::of<int>()), BlackboardError);
  EXPECT_NO_THROW(bb->declare("k", TypeInfo::of<std::string>()));  // strings convert
  EXPECT_EQ(bb->get<double>("k"), std::nullopt);                   // declared, empty
}

TEST(Blackboard, ScriptValues) {
  auto bb = Blackboard::create();
  bb->set_value("i", script::Value(std::int64_t{3}));
  EXPECT_EQ(bb->get<int>("i"), 3);
  EXPECT_THROW(bb->set_value("i", script::Value(std::string("x"))), BlackboardError);
  bb->set<std::vector<double>>("v", {1.0, 2.0});
  EXPECT_THROW(bb->get_value("v"), BlackboardError);
  EXPECT_EQ(bb->get_value("missing"), std::nullopt);
}

TEST(Blackboard, RemappingAndAutoremap) {
  auto parent = Blackboard::create();
  auto child = Blackboard::create(parent);
  child->add_remapping("inner", "outer");
  child->set<int>("inner", 1);
  EXPECT_EQ(parent->get<int>("outer"), 1);
  child->set<int>("local", 2);
  EXPECT_EQ(parent->get<int>("local"), std::nullopt);

  auto auto_child = Blackboard::create(parent);
  auto_child->enable_autoremap(true);
  auto_child->set<int>("shared", 3);
  auto_child->set<int>("_private", 4);
  EXPECT_EQ(parent->get<int>("shared"), 3);
  EXPECT_EQ(parent->get<int>("_private"), std::nullopt);
}

TEST(Blackboard, AtKeyIsTheRoot) {
  auto root = Blackboard::create();
  auto mid = Blackboard::create(root);
  auto leaf = Blackboard::create(mid);
  leaf->set<int>("@g", 9);
  EXPECT_EQ(root->get<int>("g"), 9);
  EXPECT_EQ(leaf->get<int>("@g"), 9);
  EXPECT_EQ(leaf->get<int>("g"), std::nullopt);
}

const char* kSubtreeXml = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="target := 5; other := 1"/>
      <SubTree ID="Child" goal="{target}" result="{out}" fixed="12"/>
      <SubTree ID="Auto" _autoremap="true"/>
      <SubTree ID="Global"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Child">
    <Sequence>
      <ScriptCondition code="goal == 5 &amp;&amp; fixed == '12'"/>
      <Script code="result := goal * 2; other := 100"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Auto">
    <Script code="other := other + 1; _hidden := 1"/>
  </BehaviorTree>
  <BehaviorTree ID="Global">
    <Script code="@from_global := 3"/>
  </BehaviorTree>
</root>)";

TEST(BlackboardScopes, SubTreeRemappingAutoremapAndRoot) {
  Harness h(kSubtreeXml);
  EXPECT_EQ(h.run().status, NodeStatus::kSuccess);
  EXPECT_EQ(h.blackboard().get<int>("out"), 10);
  EXPECT_EQ(h.blackboard().get<int>("other"), 2);  // Child's `other` is local; Auto's is remapped
  EXPECT_EQ(h.blackboard().get<int>("_hidden"), std::nullopt);
  EXPECT_EQ(h.blackboard().get<int>("from_global"), 3);
}

TEST(BlackboardScopes, AtKeyInPortsReachesRoot) {
  Harness h(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main"><Sequence><Script code="n := 2"/><SubTree ID="S"/></Sequence></BehaviorTree>
    <BehaviorTree ID="S"><Repeat num_cycles="{@n}"><AlwaysSuccess/></Repeat></BehaviorTree></root>)");
  EXPECT_EQ(h.run().status, NodeStatus::kSuccess);
}

TEST(BlackboardScopes, LiteralSubTreePortStaysLocalEvenWithAutoremap) {
  // BT.CPP disables auto-remapping while storing a SubTree literal.
  Harness h(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main"><Sequence><Script code="k := 'outer'"/><SubTree ID="S" k="inner" _autoremap="true"/>
      <ScriptCondition code="k == 'outer' &amp;&amp; seen == 'inner'"/></Sequence></BehaviorTree>
    <BehaviorTree ID="S"><Script code="seen := k"/></BehaviorTree></root>)");
  EXPECT_EQ(h.run().status, NodeStatus::kSuccess);
}

TEST(BlackboardScopes, SetOnRootBeforeFirstTick) {
  Harness h(tree_xml("<Repeat num_cycles=\"{n}\"><AlwaysSuccess/></Repeat>"));
  h.blackboard().set_from_string("n", "3");  // the port declared n as int: parsed now
  EXPECT_EQ(h.blackboard().get<int>("n"), 3);
  EXPECT_THROW(h.blackboard().set_from_string("n", "three"), BlackboardError);
  EXPECT_EQ(h.run().status, NodeStatus::kSuccess);
}

}  // namespace
}  // namespace c2f::bt::testing
