// Precondition, LoopInt/LoopBool/LoopDouble/LoopString and SharedQueue: BT.CPP 4.10
// script_precondition.h and loop_node.h.
#include <algorithm>
#include <deque>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "bt_test_util.hpp"

namespace c2f::bt::testing {
namespace {

std::string S(const std::string& name, const std::string& statuses) {
  return "<Scripted name=\"" + name + "\" statuses=\"" + statuses + "\"/>";
}

TEST(Precondition, FalseReturnsElseWithoutTickingTheChild) {
  Harness h(tree_xml("<Sequence><Script code=\"x := 0\"/><Precondition if=\"x &gt; 1\">" + S("c", "SUCCESS") +
                     "</Precondition></Sequence>"));
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
  const Lines l = h.take();
  EXPECT_NE(std::find(l.begin(), l.end(), "T/Sequence/Precondition: IDLE->FAILURE"), l.end());
  EXPECT_EQ(std::count_if(l.begin(), l.end(), [](const std::string& s) { return s.find("/c:") != std::string::npos; }),
            0);
}

TEST(Precondition, ElsePortGivesTheStatus) {
  Harness h(tree_xml("<Precondition if=\"false\" else=\"SUCCESS\"><AlwaysFailure/></Precondition>"));
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  Harness skip(
      tree_xml("<Sequence><Precondition if=\"false\" else=\"SKIPPED\"><AlwaysFailure/></Precondition>"
               "<AlwaysSuccess/></Sequence>"));
  EXPECT_EQ(skip.tick(), NodeStatus::kSuccess);
}

TEST(Precondition, TrueTicksTheChildAndTheNodeTurnsRunningAfterIt) {
  Harness h(tree_xml("<Precondition if=\"true\">" + S("c", "RUNNING;SUCCESS") + "</Precondition>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.take(), (Lines{"T/Precondition/c: IDLE->RUNNING", "T/Precondition: IDLE->RUNNING"}));
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
}

TEST(Precondition, AStartedChildIsNotReCheckedUntilItCompletes) {
  // The child falsifies the condition while it runs; the node goes on with it.
  Harness h(
      tree_xml("<Sequence><Script code=\"x := 2\"/><Precondition if=\"x &gt; 1\"><Sequence>"
               "<Script code=\"x := 0\"/>" +
               S("c", "RUNNING;SUCCESS") + "</Sequence></Precondition></Sequence>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
}

TEST(Precondition, ConditionFromTheBlackboardIsCompiledWhenItChanges) {
  Harness h(tree_xml("<Precondition if=\"{cond}\"><AlwaysSuccess/></Precondition>"));
  h.blackboard().set_from_string("cond", "1 > 2");
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
  h.blackboard().set_from_string("cond", "1 < 2");
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
}

TEST(Precondition, SyntaxErrorIsALoadError) {
  EXPECT_THROW(Harness(tree_xml("<Precondition if=\"x :=\"><AlwaysSuccess/></Precondition>")), LoadError);
  EXPECT_THROW(Harness(tree_xml("<Precondition if=\"true\" else=\"MAYBE\"><AlwaysSuccess/></Precondition>")),
               LoadError);
}

TEST(SharedQueue, ParsesAndPrints) {
  const auto q = StringConverter<SharedQueue<int>>::parse("1;2;3");
  ASSERT_TRUE(q);
  EXPECT_EQ(*q, (std::deque<int>{1, 2, 3}));
  EXPECT_EQ(StringConverter<SharedQueue<int>>::to_string(q), "1;2;3");
  EXPECT_TRUE(StringConverter<SharedQueue<double>>::parse("")->empty());
  EXPECT_EQ(*StringConverter<SharedQueue<std::string>>::parse("a;b"), (std::deque<std::string>{"a", "b"}));
  EXPECT_EQ(*StringConverter<SharedQueue<bool>>::parse("true;0"), (std::deque<bool>{true, false}));
  EXPECT_THROW(StringConverter<SharedQueue<int>>::parse("1;x"), ConversionError);
  EXPECT_EQ(StringConverter<SharedQueue<int>>::type_name(), "SharedQueue<int>");
}

TEST(Loop, LiteralQueueTicksTheChildOncePerItemOneItemPerTick) {
  Harness h(
      tree_xml("<Sequence><Script code=\"sum := 0\"/><LoopInt queue=\"1;2;3\" value=\"{v}\">"
               "<Script code=\"sum := sum + v\"/></LoopInt></Sequence>"));
  const RunResult r = h.run();
  EXPECT_EQ(r.status, NodeStatus::kSuccess);
  EXPECT_EQ(r.ticks, 4);  // one item per tick, then the empty queue gives if_empty
  EXPECT_EQ(h.blackboard().get<std::int64_t>("sum"), 6);
  // A new run starts from a fresh copy of the literal queue.
  EXPECT_EQ(h.run().ticks, 4);
  EXPECT_EQ(h.blackboard().get<std::int64_t>("sum"), 6);
}

TEST(Loop, EmptyQueueGivesIfEmptyWithoutTurningRunning) {
  Harness h(tree_xml("<LoopInt queue=\"\" if_empty=\"FAILURE\"><AlwaysSuccess/></LoopInt>"));
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
  EXPECT_EQ(h.take(), (Lines{"T/LoopInt: IDLE->FAILURE", "T/LoopInt: FAILURE->IDLE"}));
}

TEST(Loop, ChildFailureStopsTheLoop) {
  Harness h(
      tree_xml("<LoopDouble queue=\"0.5;1.5;2.5\" value=\"{x}\"><ScriptCondition code=\"x &lt; 1\"/></LoopDouble>"));
  const RunResult r = h.run();
  EXPECT_EQ(r.status, NodeStatus::kFailure);
  EXPECT_EQ(r.ticks, 2);
  EXPECT_EQ(h.blackboard().get<double>("x"), 1.5);
}

TEST(Loop, RunningChildKeepsItsItem) {
  Harness h(tree_xml("<LoopString queue=\"a;b\" value=\"{s}\">" + S("c", "RUNNING;SUCCESS;SUCCESS") + "</LoopString>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.blackboard().get<std::string>("s"), "a");
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);  // the child completes item a
  EXPECT_EQ(h.blackboard().get<std::string>("s"), "a");
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);  // item b
  EXPECT_EQ(h.blackboard().get<std::string>("s"), "b");
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
}

TEST(Loop, SharedQueueOnTheBlackboardIsPoppedInPlace) {
  Harness h(tree_xml("<LoopInt queue=\"{q}\" value=\"{v}\"><AlwaysSuccess/></LoopInt>"));
  auto q = std::make_shared<std::deque<int>>(std::deque<int>{4, 5});
  h.blackboard().set<SharedQueue<int>>("q", q);
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(q->size(), 1u);
  EXPECT_EQ(h.blackboard().get<int>("v"), 4);
  EXPECT_EQ(h.run().status, NodeStatus::kSuccess);
  EXPECT_TRUE(q->empty());
}

TEST(Loop, VectorAndStringEntriesAreCopiedOncePerRun) {
  Harness h(tree_xml("<LoopDouble queue=\"{q}\" value=\"{v}\"><AlwaysSuccess/></LoopDouble>"));
  h.blackboard().set<std::vector<double>>("q", {1.0, 2.0});
  EXPECT_EQ(h.run().ticks, 3);
  EXPECT_EQ(h.blackboard().get<std::vector<double>>("q")->size(), 2u);  // untouched
  Harness s(tree_xml("<LoopBool queue=\"{q}\" value=\"{b}\"><AlwaysSuccess/></LoopBool>"));
  s.blackboard().set_from_string("q", "true;false;true");
  EXPECT_EQ(s.run().ticks, 4);
  EXPECT_EQ(s.blackboard().get<bool>("b"), true);
}

TEST(Loop, MissingEntryGivesIfEmpty) {
  Harness h(tree_xml("<LoopInt queue=\"{nothing}\" if_empty=\"SKIPPED\"><AlwaysFailure/></LoopInt>"));
  EXPECT_EQ(h.tick(), NodeStatus::kSkipped);
}

TEST(Loop, BadLiteralQueueIsALoadError) {
  EXPECT_THROW(Harness(tree_xml("<LoopInt queue=\"1;two\"><AlwaysSuccess/></LoopInt>")), LoadError);
}

}  // namespace
}  // namespace c2f::bt::testing
