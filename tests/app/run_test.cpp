// `c2f run --backend none`: final status, tick count, ordered transitions, exit codes.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"

namespace c2f::app::testing {
namespace {

using nlohmann::json;

json run_json(const std::vector<std::string>& args, int expected_exit) {
  const CommandResult r = run_c2f(args);
  EXPECT_EQ(r.exit_code, expected_exit) << r.err;
  try {
    return json::parse(r.out);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not JSON: " << r.out << "\n" << r.err;
    return json::object();
  }
}

// [path, previous, new] of every transition, without times.
std::vector<std::vector<std::string>> steps(const json& j) {
  std::vector<std::vector<std::string>> out;
  for (const auto& t : j.at("transitions")) out.push_back({t[1], t[2], t[3]});
  return out;
}

TEST(Run, SequenceWithScriptedActionGivesTheFullTrace) {
  TempDir dir;
  const std::string tree = dir.write("t.xml", main_tree(R"(    <Sequence name="seq">
      <Scripted name="act" statuses="RUNNING;SUCCESS"/>
      <AlwaysSuccess name="done"/>
    </Sequence>)"));
  const json j = run_json({"run", tree, "--backend", "none", "--json"}, 0);
  EXPECT_EQ(j.at("status"), "SUCCESS");
  EXPECT_EQ(j.at("ticks"), 2);
  const std::vector<std::vector<std::string>> expected = {
      {"Main/seq", "IDLE", "RUNNING"},
      {"Main/seq/act", "IDLE", "RUNNING"},
      {"Main/seq/act", "RUNNING", "SUCCESS"},
      {"Main/seq/done", "IDLE", "SUCCESS"},
      // BT.CPP SequenceNode resets its children when it completes, then the root is reset by
      // tickExactlyOnce: every transition back to IDLE is reported.
      {"Main/seq/act", "SUCCESS", "IDLE"},
      {"Main/seq/done", "SUCCESS", "IDLE"},
      {"Main/seq", "RUNNING", "SUCCESS"},
      {"Main/seq", "SUCCESS", "IDLE"}};
  EXPECT_EQ(steps(j), expected);
  // Times: first tick at 0, second after one 20 ms period.
  EXPECT_DOUBLE_EQ(j.at("transitions")[0][0].get<double>(), 0.0);
  EXPECT_NEAR(j.at("transitions")[2][0].get<double>(), 0.02, 1e-12);
}

TEST(Run, TickPeriodAndFailureExitCode) {
  TempDir dir;
  const std::string tree =
      dir.write("t.xml", main_tree("    <Scripted name=\"act\" statuses=\"RUNNING;RUNNING;FAILURE\"/>"));
  const json j = run_json({"run", tree, "--backend", "none", "--json", "--tick-ms", "100"}, 1);
  EXPECT_EQ(j.at("status"), "FAILURE");
  EXPECT_EQ(j.at("ticks"), 3);
  const auto& last = j.at("transitions").back();
  EXPECT_NEAR(last[0].get<double>(), 0.2, 1e-12);
  EXPECT_EQ(last[3], "IDLE");
}

TEST(Run, MaxTicksStopsARunningTreeAndHaltsIt) {
  TempDir dir;
  const std::string tree = dir.write("t.xml", main_tree("    <Scripted name=\"act\" statuses=\"RUNNING\"/>"));
  const json j = run_json({"run", tree, "--backend", "none", "--json", "--max-ticks", "5"}, 1);
  EXPECT_EQ(j.at("status"), "RUNNING");
  EXPECT_EQ(j.at("ticks"), 5);
  const std::vector<std::vector<std::string>> expected = {{"Main/act", "IDLE", "RUNNING"},
                                                          {"Main/act", "RUNNING", "IDLE"}};
  EXPECT_EQ(steps(j), expected);  // the halt at the end is reported too
  const CommandResult text = run_c2f({"run", tree, "--backend", "none", "--max-ticks", "3"});
  EXPECT_EQ(text.exit_code, 1);
  EXPECT_NE(text.out.find("RUNNING"), std::string::npos) << text.out;
}

TEST(Run, SetWritesRootBlackboardEntriesBeforeTheFirstTick) {
  TempDir dir;
  const std::string tree = dir.write("t.xml", main_tree(R"(    <Sequence>
      <ScriptCondition code="count == 3 &amp;&amp; name == 'box'"/>
      <Repeat num_cycles="{n}">
        <AlwaysSuccess/>
      </Repeat>
    </Sequence>)"));
  json j =
      run_json({"run", tree, "--backend", "none", "--json", "--set", "count=3", "--set", "name=box", "--set", "n=2"},
               0);
  EXPECT_EQ(j.at("status"), "SUCCESS");
  j = run_json({"run", tree, "--backend", "none", "--json", "--set", "count=4", "--set", "name=box", "--set", "n=2"},
               1);
  EXPECT_EQ(j.at("status"), "FAILURE");
}

TEST(Run, BadInputExitsWithTwo) {
  TempDir dir;
  const std::string good = dir.write("good.xml", main_tree("    <AlwaysSuccess/>"));
  const std::string typed =
      dir.write("typed.xml", main_tree("    <Repeat num_cycles=\"{n}\">\n      <AlwaysSuccess/>\n    </Repeat>"));
  const std::string broken = dir.write("broken.xml", main_tree("    <AlwaysSucess/>"));
  CommandResult r = run_c2f({"run", broken, "--backend", "none"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind(broken + ":3:", 0), 0u) << r.err;
  r = run_c2f({"run", good, "--backend", "warp"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("warp"), std::string::npos) << r.err;
  r = run_c2f({"run", good, "--backend", "none", "--set", "novalue"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("KEY=VALUE"), std::string::npos) << r.err;
  r = run_c2f({"run", typed, "--backend", "none", "--set", "n=many"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("many"), std::string::npos) << r.err;
  r = run_c2f({"run", good, "--backend", "none", "--tick-ms", "0"});
  EXPECT_EQ(r.exit_code, 2);
  r = run_c2f({"run", good, "--backend", "none", "--max-ticks", "lots"});
  EXPECT_EQ(r.exit_code, 2);
  r = run_c2f({"run", (dir.path() / "absent.xml").string(), "--backend", "none"});
  EXPECT_EQ(r.exit_code, 2);
}

TEST(Run, ScriptErrorAtTickTimeIsBadInput) {
  TempDir dir;
  const std::string tree = dir.write("t.xml", main_tree("    <Script code=\"x := missing + 1\"/>"));
  const CommandResult r = run_c2f({"run", tree, "--backend", "none"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
}

TEST(Run, VerboseLogsEveryTransition) {
  TempDir dir;
  const std::string tree = dir.write("t.xml", main_tree("    <Scripted name=\"act\" statuses=\"RUNNING;SUCCESS\"/>"));
  const CommandResult r = run_c2f({"run", tree, "--backend", "none", "--verbose"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Main/act"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("RUNNING"), std::string::npos);
  EXPECT_NE(r.out.find("SUCCESS"), std::string::npos);
  EXPECT_NE(r.out.find("0.020"), std::string::npos) << r.out;
}

TEST(Run, HelloExampleSucceeds) {
  const json j =
      run_json({"run", std::string(C2F_SOURCE_DIR) + "/trees/examples/hello.xml", "--backend", "none", "--json"}, 0);
  EXPECT_EQ(j.at("status"), "SUCCESS");
  EXPECT_GT(j.at("ticks").get<int>(), 3);
}

}  // namespace
}  // namespace c2f::app::testing
