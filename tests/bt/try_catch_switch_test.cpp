// TryCatch and Switch2..Switch6: BT.CPP 4.10 try_catch_node.cpp and switch_node.h/.cpp.
#include <gtest/gtest.h>

#include "bt_test_util.hpp"

namespace c2f::bt::testing {
namespace {

std::string S(const std::string& name, const std::string& statuses) {
  return "<Scripted name=\"" + name + "\" statuses=\"" + statuses + "\"/>";
}

TEST(TryCatch, AllTryChildrenSucceedTheCatchIsNotTicked) {
  Harness h(tree_xml("<TryCatch>" + S("a", "SUCCESS") + S("b", "SUCCESS") + S("catch", "SUCCESS") + "</TryCatch>"));
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(h.take(), (Lines{"T/TryCatch: IDLE->RUNNING", "T/TryCatch/a: IDLE->SUCCESS", "T/TryCatch/b: IDLE->SUCCESS",
                             "T/TryCatch/a: SUCCESS->IDLE", "T/TryCatch/b: SUCCESS->IDLE",
                             "T/TryCatch: RUNNING->SUCCESS", "T/TryCatch: SUCCESS->IDLE"}));
}

TEST(TryCatch, FailureRunsTheCatchInTheSameTickAndFails) {
  Harness h(tree_xml("<TryCatch>" + S("a", "SUCCESS") + S("b", "FAILURE") + S("catch", "SUCCESS") + "</TryCatch>"));
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
  EXPECT_EQ(h.take(),
            (Lines{"T/TryCatch: IDLE->RUNNING", "T/TryCatch/a: IDLE->SUCCESS", "T/TryCatch/b: IDLE->FAILURE",
                   "T/TryCatch/a: SUCCESS->IDLE", "T/TryCatch/b: FAILURE->IDLE", "T/TryCatch/catch: IDLE->SUCCESS",
                   "T/TryCatch/catch: SUCCESS->IDLE", "T/TryCatch: RUNNING->FAILURE", "T/TryCatch: FAILURE->IDLE"}));
}

TEST(TryCatch, RunningCatchIsTickedOnAndAFailingCatchStillGivesFailure) {
  Harness h(tree_xml("<TryCatch>" + S("a", "RUNNING;FAILURE") + S("catch", "RUNNING;FAILURE") + "</TryCatch>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);  // try block running
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);  // a failed, catch running
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);  // catch done
  auto* a = dynamic_cast<ScriptedNode*>(h.tree().find_node("T/TryCatch/a"));
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->tick_count(), 2u);  // the catch phase does not tick the try block
}

TEST(TryCatch, SkippedTryBlockIsSkipped) {
  Harness h(tree_xml("<TryCatch><AlwaysFailure _skipIf=\"true\"/>" + S("catch", "SUCCESS") + "</TryCatch>"));
  EXPECT_EQ(h.tick(), NodeStatus::kSkipped);
}

TEST(TryCatch, CatchOnHaltRunsTheCatchWhenHaltedInTheTryBlock) {
  Harness h(tree_xml("<TryCatch catch_on_halt=\"true\">" + S("a", "RUNNING") + S("catch", "SUCCESS") + "</TryCatch>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  h.take();
  h.tree().halt();
  EXPECT_EQ(h.take(), (Lines{"T/TryCatch/a: RUNNING->IDLE", "T/TryCatch/catch: IDLE->SUCCESS",
                             "T/TryCatch/catch: SUCCESS->IDLE", "T/TryCatch: RUNNING->IDLE"}));
}

TEST(TryCatch, WithoutCatchOnHaltTheCatchIsNotRunOnHalt) {
  Harness h(tree_xml("<TryCatch>" + S("a", "RUNNING") + S("catch", "SUCCESS") + "</TryCatch>"));
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  h.take();
  h.tree().halt();
  EXPECT_EQ(h.take(), (Lines{"T/TryCatch/a: RUNNING->IDLE", "T/TryCatch: RUNNING->IDLE"}));
}

TEST(TryCatch, NeedsTwoChildren) {
  EXPECT_THROW(Harness(tree_xml("<TryCatch><AlwaysSuccess/></TryCatch>")), LoadError);
}

TEST(Switch, CaseMatching) {
  const EnumRegistry enums;
  EXPECT_TRUE(switch_case_matches("abc", "abc", enums));
  EXPECT_TRUE(switch_case_matches("5", "5.0", enums));
  EXPECT_TRUE(switch_case_matches("-7", "-7", enums));
  EXPECT_FALSE(switch_case_matches("5abc", "5", enums));
  EXPECT_FALSE(switch_case_matches("42xxxx", "42", enums));
  EXPECT_FALSE(switch_case_matches("1", "2", enums));
  EXPECT_FALSE(switch_case_matches(" 1", "1", enums));
}

std::string switch3() {
  return tree_xml("<Switch3 variable=\"{v}\" case_1=\"1\" case_2=\"42\" case_3=\"blue\">" +
                  S("one", "RUNNING;SUCCESS") + S("answer", "SUCCESS") + S("blue", "FAILURE") + S("other", "SUCCESS") +
                  "</Switch3>");
}

TEST(Switch, SelectsTheMatchingCaseAndTurnsRunningOnlyAfterTheChild) {
  Harness h(switch3());
  h.blackboard().set_from_string("v", "42.0");
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(h.take(), (Lines{"T/Switch3/answer: IDLE->SUCCESS", "T/Switch3/answer: SUCCESS->IDLE",
                             "T/Switch3: IDLE->SUCCESS", "T/Switch3: SUCCESS->IDLE"}));
  h.blackboard().set_from_string("v", "blue");
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);
}

TEST(Switch, NoMatchOrNoVariableTicksTheDefault) {
  Harness h(switch3());
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);  // {v} empty: default
  EXPECT_EQ(h.take()[0], "T/Switch3/other: IDLE->SUCCESS");
  h.blackboard().set_from_string("v", "7");
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(h.take()[0], "T/Switch3/other: IDLE->SUCCESS");
}

TEST(Switch, ChangingCaseHaltsTheRunningChild) {
  Harness h(switch3());
  h.blackboard().set<int>("v", 1);  // an int entry reads as text "1"
  EXPECT_EQ(h.tick(), NodeStatus::kRunning);
  EXPECT_EQ(h.take(), (Lines{"T/Switch3/one: IDLE->RUNNING", "T/Switch3: IDLE->RUNNING"}));
  h.blackboard().set<int>("v", 42);
  EXPECT_EQ(h.tick(), NodeStatus::kSuccess);
  EXPECT_EQ(h.take(),
            (Lines{"T/Switch3/one: RUNNING->IDLE", "T/Switch3/answer: IDLE->SUCCESS", "T/Switch3/answer: SUCCESS->IDLE",
                   "T/Switch3: RUNNING->SUCCESS", "T/Switch3: SUCCESS->IDLE"}));
}

TEST(Switch, EnumeratorsCompareByValue) {
  enum class Colour { kRed = 1, kBlue = 2 };
  Factory factory;
  factory.register_enum<Colour>("Colour", {{"RED", Colour::kRed}, {"BLUE", Colour::kBlue}});
  Harness h(tree_xml("<Switch2 variable=\"{v}\" case_1=\"RED\" case_2=\"BLUE\">" + S("red", "SUCCESS") +
                     S("blue", "FAILURE") + S("other", "SUCCESS") + "</Switch2>"),
            &factory);
  h.blackboard().set_from_string("v", "2");
  EXPECT_EQ(h.tick(), NodeStatus::kFailure);  // "2" == BLUE
}

TEST(Switch, EveryArityHasNPlusOneChildren) {
  for (int n = 2; n <= 6; ++n) {
    std::string body = "<Switch" + std::to_string(n) + " variable=\"x\"";
    for (int i = 1; i <= n; ++i) body += " case_" + std::to_string(i) + "=\"" + std::to_string(i) + "\"";
    body += ">";
    for (int i = 0; i <= n; ++i) body += "<AlwaysSuccess/>";
    EXPECT_NO_THROW(Harness(tree_xml(body + "</Switch" + std::to_string(n) + ">"))) << n;
    EXPECT_THROW(Harness(tree_xml(body + "<AlwaysSuccess/></Switch" + std::to_string(n) + ">")), LoadError) << n;
  }
}

}  // namespace
}  // namespace c2f::bt::testing
