// `c2f nodes`, `--help`, `--version`.
#include <gtest/gtest.h>

#include "cli_test_util.hpp"

namespace c2f::app::testing {
namespace {

TEST(Nodes, TextListsEveryBuiltInWithPorts) {
  const CommandResult r = run_c2f({"nodes"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string out = "\n" + r.out;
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
                         "Scripted",
                         "AsyncSequence",
                         "AsyncFallback",
                         "SequenceStar",
                         "TryCatch",
                         "Precondition",
                         "UnsetBlackboard",
                         "Switch2",
                         "Switch3",
                         "Switch4",
                         "Switch5",
                         "Switch6",
                         "LoopInt",
                         "LoopBool",
                         "LoopDouble",
                         "LoopString",
                         "WasEntryUpdated",
                         "SkipUnlessUpdated",
                         "WaitValueUpdate"}) {
    EXPECT_NE(out.find(std::string("\n") + id + " ("), std::string::npos) << id;
  }
  for (const char* port : {"num_cycles", "num_attempts", "success_count", "failure_count", "max_failures", "delay_msec",
                           "then_skip", "output_key", "statuses", "code", "msec"}) {
    EXPECT_NE(r.out.find(port), std::string::npos) << port;
  }
}

TEST(Nodes, XmlIsATreeNodesModel) {
  const CommandResult r = run_c2f({"nodes", "--xml", "--builtins"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("<TreeNodesModel>"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("BTCPP_format=\"4\""), std::string::npos);
  EXPECT_NE(r.out.find("Scripted"), std::string::npos);
}

TEST(Cli, HelpAndVersion) {
  CommandResult r = run_c2f({"--help"});
  EXPECT_EQ(r.exit_code, 0);
  for (const char* cmd : {"validate", "nodes", "run"}) EXPECT_NE(r.out.find(cmd), std::string::npos) << cmd;
  r = run_c2f({"--version"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("c2f ", 0), 0u) << r.out;
  r = run_c2f({"no-such-command"});
  EXPECT_EQ(r.exit_code, 2);
  r = run_c2f({});
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace c2f::app::testing
