// Cost of ticking and loading trees of built-in nodes (issue 2):
//   (a) a Sequence of 100 AlwaysSuccess: ns per tick and per node tick (target: < 2 us per tick);
//   (b) a ReactiveSequence of 10 ScriptConditions over a RUNNING action;
//   (c) a 10-deep tree of nested Sequences with 1,000 leaves;
//   (d) loading a 1,000-node XML document.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "bt/clock.hpp"
#include "bt/factory.hpp"

namespace {

using c2f::bt::Factory;
using c2f::bt::ManualClock;
using c2f::bt::NodeStatus;

std::string wrap(const std::string& body) {
  return "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\"><BehaviorTree ID=\"Main\">" + body +
         "</BehaviorTree></root>";
}

std::string sequence_of_leaves(int n) {
  std::string xml = "<Sequence>";
  for (int i = 0; i < n; ++i) xml += "<AlwaysSuccess/>";
  return xml + "</Sequence>";
}

// depth nested Sequences, each holding leaves_per_level AlwaysSuccess leaves before its child.
std::string nested_sequences(int depth, int leaves_per_level) {
  std::string open;
  std::string close;
  for (int d = 0; d < depth; ++d) {
    open += "<Sequence>";
    for (int i = 0; i < leaves_per_level; ++i) open += "<AlwaysSuccess/>";
    close += "</Sequence>";
  }
  return open + close;
}

std::unique_ptr<Factory> make_factory() {
  auto factory = std::make_unique<Factory>();
  factory->set_clock(std::make_shared<ManualClock>());
  return factory;
}

void tick_tree(benchmark::State& state, const std::string& xml, NodeStatus expected, double node_ticks_per_tick) {
  const auto factory = make_factory();
  auto tree = factory->create_tree_from_text(xml, "bench.xml");
  if (tree.tick_once() != expected) {
    state.SkipWithError("unexpected status");
    return;
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(tree.tick_once());
  }
  state.counters["node_ticks"] = benchmark::Counter(node_ticks_per_tick, benchmark::Counter::kIsIterationInvariantRate |
                                                                             benchmark::Counter::kInvert);
}

// (a) 100 leaves + the Sequence: 101 node ticks per tick.
void BM_Sequence100(benchmark::State& state) {
  tick_tree(state, wrap(sequence_of_leaves(100)), NodeStatus::kSuccess, 101);
}
BENCHMARK(BM_Sequence100);

// (b) every tick re-evaluates the 10 conditions, then ticks the RUNNING action: 12 node ticks.
void BM_ReactiveSequence10Conditions(benchmark::State& state) {
  std::string body = "<Sequence><Script code=\"x := 1; limit := 100\"/><ReactiveSequence>";
  for (int i = 0; i < 10; ++i) body += "<ScriptCondition code=\"x + " + std::to_string(i) + " &lt; limit\"/>";
  body += "<Scripted statuses=\"RUNNING\"/></ReactiveSequence></Sequence>";
  // The outer Sequence and the Script run once; then Sequence + ReactiveSequence + 10 + 1 per tick.
  tick_tree(state, wrap(body), NodeStatus::kRunning, 13);
}
BENCHMARK(BM_ReactiveSequence10Conditions);

// (c) 10 levels x 100 leaves = 1,000 leaves, 10 Sequences.
void BM_NestedSequences1000Leaves(benchmark::State& state) {
  tick_tree(state, wrap(nested_sequences(10, 100)), NodeStatus::kSuccess, 1010);
}
BENCHMARK(BM_NestedSequences1000Leaves);

// (d) 1,000 nodes: 10 Sequences of 99 leaves + the root Sequence ... = 1 + 10 * (1 + 99) - 1.
void BM_Load1000Nodes(benchmark::State& state) {
  std::string body = "<Sequence>";
  for (int s = 0; s < 9; ++s) body += sequence_of_leaves(99);
  body += sequence_of_leaves(98);
  body += "</Sequence>";
  const std::string xml = wrap(body);  // 1 + 9 * 100 + 99 = 1,000 nodes
  const auto factory = make_factory();
  for (auto _ : state) {
    auto tree = factory->create_tree_from_text(xml, "bench.xml");
    benchmark::DoNotOptimize(tree.nodes().size());
  }
  const auto tree = factory->create_tree_from_text(xml, "bench.xml");
  state.counters["nodes"] = static_cast<double>(tree.nodes().size());
}
BENCHMARK(BM_Load1000Nodes);

}  // namespace
