// WasEntryUpdated, SkipUnlessUpdated, WaitValueUpdate and UnsetBlackboard: BT.CPP 4.10
// updated_action.cpp, updated_decorator.cpp, unset_blackboard_node.h (entries' sequence ids).
#include <gtest/gtest.h>

#include "bt_test_util.hpp"

namespace c2f::bt::testing {
namespace {

TEST(WasEntryUpdated, SucceedsOnceAfterEachWrite) {
  Harness h(tree_xml("<WasEntryUpdated entry=\"{k}\"/>"));
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);  // declared at load, never written
  h.blackboard().set<int>("k", 1);
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
  h.blackboard().set<int>("k", 1);  // the same value is still a write
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
}

TEST(WasEntryUpdated, PlainKeyAndMissingEntry) {
  Harness h(tree_xml("<WasEntryUpdated entry=\"k\"/>"));
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);  // no such entry
  h.blackboard().set_from_string("k", "x");
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
}

TEST(WasEntryUpdated, ScriptWritesCount) {
  Harness h(tree_xml("<Sequence><Script code=\"n := 1\"/><WasEntryUpdated entry=\"{n}\"/></Sequence>"));
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
}

TEST(SkipUnlessUpdated, SkipsUntilTheEntryIsWritten) {
  Harness h(
      tree_xml("<Sequence><SkipUnlessUpdated entry=\"{k}\"><Scripted name=\"c\" statuses=\"FAILURE\"/>"
               "</SkipUnlessUpdated><AlwaysSuccess/></Sequence>"));
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);  // skipped: the Sequence goes on
  h.blackboard().set<double>("k", 2.0);
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);  // written: the child runs and fails
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
}

TEST(SkipUnlessUpdated, ARunningChildIsTickedOnWithoutAnUpdate) {
  Harness h(
      tree_xml("<SkipUnlessUpdated entry=\"{k}\"><Scripted name=\"c\" statuses=\"RUNNING;SUCCESS\"/>"
               "</SkipUnlessUpdated>"));
  h.blackboard().set<int>("k", 1);
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.take(), (Lines{"T/SkipUnlessUpdated/c: IDLE->RUNNING", "T/SkipUnlessUpdated: IDLE->RUNNING"}));
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
}

TEST(WaitValueUpdate, RunsUntilTheEntryIsWritten) {
  Harness h(tree_xml("<WaitValueUpdate entry=\"{k}\"><AlwaysSuccess/></WaitValueUpdate>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  h.blackboard().set_from_string("k", "now");
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);  // waits for the next write
}

TEST(UnsetBlackboard, RemovesTheEntry) {
  Harness h(tree_xml("<Sequence><Script code=\"k := 3\"/><UnsetBlackboard key=\"k\"/></Sequence>"));
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(h.blackboard().get_entry("k"), nullptr);
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);  // and again: absent is fine
}

TEST(UnsetBlackboard, OnlyThisScope) {
  auto parent = Blackboard::create();
  parent->set<int>("k", 1);
  auto child = Blackboard::create(parent);
  child->enable_autoremap(true);
  child->unset("k");
  EXPECT_NE(child->get_entry("k"), nullptr);  // the parent's entry stays
  parent->unset("k");
  EXPECT_EQ(child->get_entry("k"), nullptr);
}

}  // namespace
}  // namespace c2f::bt::testing
