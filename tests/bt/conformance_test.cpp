// Conformance traces: each tests/bt/conformance/NAME.xml runs with tick_once() (BT.CPP
// tickExactlyOnce) until it stops RUNNING, the clock advancing 20 ms after each tick, and must
// give NAME.trace's final status, tick count and ordered transitions (path, previous, new).
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "bt_test_util.hpp"

namespace c2f::bt::testing {
namespace {

namespace fs = std::filesystem;

struct Expected {
  std::string status;
  int ticks = -1;
  Lines transitions;  ///< "path: PREV->NEW"
};

Expected read_trace(const fs::path& path) {
  Expected e;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string a, b, c;
    if (!(words >> a)) continue;
    if (a == "status") {
      words >> e.status;
    } else if (a == "ticks") {
      words >> e.ticks;
    } else if (words >> b >> c) {
      e.transitions.push_back(a + ": " + b + "->" + c);
    } else {
      ADD_FAILURE() << path << ": bad line '" << line << "'";
    }
  }
  return e;
}

std::vector<std::string> trace_names() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(C2F_BT_CONFORMANCE_DIR)) {
    if (entry.path().extension() == ".xml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

class Conformance : public ::testing::TestWithParam<std::string> {};

TEST_P(Conformance, MatchesBehaviorTreeCppTrace) {
  const fs::path dir(C2F_BT_CONFORMANCE_DIR);
  const Expected expected = read_trace(dir / (GetParam() + ".trace"));
  ASSERT_FALSE(expected.status.empty()) << "missing " << GetParam() << ".trace";
  std::ifstream in(dir / (GetParam() + ".xml"));
  std::stringstream xml;
  xml << in.rdbuf();
  Harness h(xml.str());
  const RunResult r = h.run(1000);
  EXPECT_EQ(to_string(r.status), expected.status);
  EXPECT_EQ(r.ticks, expected.ticks);
  EXPECT_EQ(h.take(), expected.transitions);
}

INSTANTIATE_TEST_SUITE_P(Traces, Conformance, ::testing::ValuesIn(trace_names()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace c2f::bt::testing
