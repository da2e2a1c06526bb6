// The 120 reference traces of ../shared/btcpp-reference (BehaviorTree.CPP 4.10.0, see its
// README): each rNNN.xml is ticked with tick_once() (BT.CPP tickExactlyOnce) until the root
// stops RUNNING, at most 30 ticks, then halted (haltTree) if still RUNNING, recording every
// transition (to IDLE included). Status, tick count and the ordered transitions
// [name, previous, new] must equal rNNN.expected.json.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bt_test_util.hpp"

namespace c2f::bt::testing {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxTicks = 30;

struct Trace {
  std::string status;
  int ticks = 0;
  Lines transitions;  ///< "name: PREV->NEW"
};

Trace read_expected(const fs::path& path) {
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  Trace t;
  t.status = j.at("status").get<std::string>();
  t.ticks = j.at("ticks").get<int>();
  for (const auto& tr : j.at("transitions")) {
    t.transitions.push_back(tr.at(0).get<std::string>() + ": " + tr.at(1).get<std::string>() + "->" +
                            tr.at(2).get<std::string>());
  }
  return t;
}

/// Ticks like the README says (and as `c2f run --max-ticks 30` does).
Trace run_reference_tree(const fs::path& xml) {
  Factory factory;
  factory.set_clock(std::make_shared<ManualClock>());
  Tree tree = factory.create_tree_from_file(xml);
  auto recorder = std::make_shared<Recorder>();
  tree.add_observer(recorder);
  Trace t;
  NodeStatus s = NodeStatus::kIdle;
  do {
    s = tree.tick_once();
    ++t.ticks;
  } while (s == NodeStatus::kRunning && t.ticks < kMaxTicks);
  if (s == NodeStatus::kRunning) tree.halt();
  t.status = std::string(to_string(s));
  for (const Transition& tr : recorder->transitions) {
    const std::string name = tr.path.substr(tr.path.rfind('/') + 1);
    t.transitions.push_back(name + ": " + std::string(to_string(tr.previous)) + "->" +
                            std::string(to_string(tr.current)));
  }
  return t;
}

std::vector<std::string> reference_names() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(C2F_BTCPP_REFERENCE_DIR, ec)) {
    if (entry.path().extension() == ".xml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

TEST(BtcppReference, AllTracesArePresent) {
  // CI clones the repository with shared/ beside it; without it the traces below do not run.
  EXPECT_EQ(reference_names().size(), 120u) << "expected 120 rNNN.xml in " << C2F_BTCPP_REFERENCE_DIR;
}

class BtcppReference : public ::testing::TestWithParam<std::string> {};

TEST_P(BtcppReference, MatchesBehaviorTreeCpp410) {
  const fs::path dir(C2F_BTCPP_REFERENCE_DIR);
  const Trace expected = read_expected(dir / (GetParam() + ".expected.json"));
  const Trace got = run_reference_tree(dir / (GetParam() + ".xml"));
  EXPECT_EQ(got.status, expected.status);
  EXPECT_EQ(got.ticks, expected.ticks);
  EXPECT_EQ(got.transitions, expected.transitions);
}

INSTANTIATE_TEST_SUITE_P(Traces, BtcppReference, ::testing::ValuesIn(reference_names()),
                         [](const auto& info) { return info.param; });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(BtcppReference);

}  // namespace
}  // namespace c2f::bt::testing
