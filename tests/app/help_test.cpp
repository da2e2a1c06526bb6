// The help texts and messages describe the program as it is: `run --help` names the three
// backends and what --json prints for each, an unknown backend is named as such, and the
// experiment subcommands each give their own --trials default.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_test_util.hpp"

namespace c2f::app::testing {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(Help, RunNamesEveryBackendAndNoFutureOnes) {
  const CommandResult r = run_c2f({"run", "--help"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* stale : {"later", "so far", "not yet"}) {
    EXPECT_FALSE(contains(r.out, stale)) << stale << "\n" << r.out;
  }
  for (const char* part : {"none (built-in and Scripted nodes only)", "sim (the simulated cell", "mg400 (the arm",
                           "without transitions", "docs/running.md"}) {
    EXPECT_TRUE(contains(r.out, part)) << part << "\n" << r.out;
  }
}

TEST(Help, UnknownBackendIsNamedWithTheCloseOne) {
  TempDir dir;
  const std::string tree = dir.write("t.xml", main_tree("<AlwaysSuccess/>"));
  CommandResult r = run_c2f({"run", tree, "--backend", "Sim"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--backend 'Sim': unknown backend; expected none, sim or mg400 (did you mean 'sim'?)"))
      << r.err;
  EXPECT_FALSE(contains(r.err, "not yet available")) << r.err;
  r = run_c2f({"run", tree, "--backend", "warp"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--backend 'warp': unknown backend; expected none, sim or mg400\n")) << r.err;
}

TEST(Help, ExperimentTrialsDefaultIsTheSubcommandsOwn) {
  const CommandResult coarse = run_c2f({"experiment", "coarse", "--help"});
  ASSERT_EQ(coarse.exit_code, 0) << coarse.err;
  EXPECT_TRUE(contains(coarse.out, "Trials per object (default 10)")) << coarse.out;
  EXPECT_FALSE(contains(coarse.out, "default 30")) << coarse.out;
  const CommandResult fine = run_c2f({"experiment", "fine", "--help"});
  ASSERT_EQ(fine.exit_code, 0) << fine.err;
  EXPECT_TRUE(contains(fine.out, "Trials per object and method (default 30)")) << fine.out;
  EXPECT_FALSE(contains(fine.out, "coarse 10")) << fine.out;
  for (const std::string& out : {coarse.out, fine.out}) {
    EXPECT_TRUE(contains(out, "--no-paper")) << out;
    EXPECT_FALSE(contains(out, "{false}")) << out;
  }
}

TEST(Help, SimJsonHasTheDocumentedKeysAndNoTransitions) {
  TempDir dir;
  const std::string source(C2F_SOURCE_DIR);
  const CommandResult r = run_c2f({"run", source + "/trees/push_to_pose.xml", "--backend", "sim", "--scene",
                                   source + "/sim/scenes/push_single.xml", "--no-db", "--json", "--max-ticks", "5"});
  ASSERT_NE(r.exit_code, 2) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"status", "ticks", "sim_time_s", "wall_time_s", "objects", "reason"}) {
    EXPECT_TRUE(j.contains(key)) << key << "\n" << r.out;
  }
  EXPECT_FALSE(j.contains("transitions")) << r.out;
}

TEST(Help, NodesMarkdownIsAReferencePage) {
  const CommandResult r = run_c2f({"nodes", "--markdown"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("# Node types\n", 0), 0u) << r.out.substr(0, 200);
  for (const char* part :
       {"## Built-in nodes", "### Controls", "#### Sequence\n", "#### Repeat\n",
        "| `num_cycles` | input | int | required |", "## Project nodes (skills)", "#### PushStage1\n"}) {
    EXPECT_TRUE(contains(r.out, part)) << part;
  }
  EXPECT_EQ(run_c2f({"nodes", "--markdown", "--xml"}).exit_code, 2);
}

}  // namespace
}  // namespace c2f::app::testing
