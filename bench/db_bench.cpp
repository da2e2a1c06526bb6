// Trial-database write throughput (issue 6: at least 200,000 transitions per second).
// Each iteration logs one trial of `range(0)` transitions through TrialLogger (buffered) and
// commits it with end_trial (one transaction, prepared statements), into a WAL database in
// the system temp folder. items_per_second is transitions (or samples) per second of wall-clock
// time, end to end (buffering + insert + commit).
#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>

#include "bt/factory.hpp"
#include "bt/tree.hpp"
#include "db/bt_observer.hpp"
#include "db/database.hpp"
#include "db/trial_logger.hpp"

namespace {

using namespace c2f::db;

/// A fresh database file, removed at the end.
struct BenchDatabase {
  BenchDatabase()
      : path((std::filesystem::temp_directory_path() / fmt::format("c2f_db_bench_{}.db", ::getpid())).string()) {
    remove();
  }
  ~BenchDatabase() { remove(); }
  void remove() const {
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
  }
  std::string path;
};

/// Paths like those of the box-packing tree.
std::vector<std::string> node_paths() {
  std::vector<std::string> paths;
  for (int object = 1; object <= 3; ++object) {
    for (const char* leaf :
         {"CoarseReach", "InitialPushPose", "PushStage1", "PushStage2", "Relocalise", "PushStage3"}) {
      paths.push_back(fmt::format("BoxPacking/PushToPose#{}/{}", object, leaf));
    }
  }
  return paths;
}

void BM_InsertTransitions(benchmark::State& state) {
  BenchDatabase file;
  auto database = Database::open(file.path, OpenMode::kReadWrite);
  TrialLogger logger(database, RunInfo{});
  const std::vector<std::string> paths = node_paths();
  const auto per_trial = static_cast<int>(state.range(0));
  int trial_index = 0;
  for (auto _ : state) {
    TrialInfo info;
    info.trial_index = trial_index++;
    info.method = "multi";
    info.object = "cuboid";
    logger.begin_trial(info);
    for (int k = 0; k < per_trial; ++k) {
      const std::string& path = paths[static_cast<std::size_t>(k) % paths.size()];
      logger.log_transition({0.02 * k, static_cast<std::uint16_t>(k % paths.size()), path,
                             path.substr(path.rfind('/') + 1), k % 2 ? "RUNNING" : "IDLE",
                             k % 2 ? "SUCCESS" : "RUNNING"});
    }
    benchmark::DoNotOptimize(logger.end_trial(TrialResult{}));
  }
  state.SetItemsProcessed(state.iterations() * per_trial);
}
BENCHMARK(BM_InsertTransitions)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_InsertSamples(benchmark::State& state) {
  BenchDatabase file;
  auto database = Database::open(file.path, OpenMode::kReadWrite);
  TrialLogger logger(database, RunInfo{});
  const auto per_trial = static_cast<int>(state.range(0));
  int trial_index = 0;
  for (auto _ : state) {
    TrialInfo info;
    info.trial_index = trial_index++;
    info.method = "multi";
    info.object = "cuboid";
    logger.begin_trial(info);
    for (int k = 0; k < per_trial; ++k) {
      Sample sample;
      sample.time_s = 0.02 * k;
      sample.ee_x_mm = 0.1 * k;
      sample.object = PlanarPoseMm{0.1 * k, 1.0, 2.0};
      sample.stage = 1 + k % 3;
      sample.contact_depth_mm = 3.0;
      sample.contact_angle_deg = 1.0;
      logger.log_sample(sample);
    }
    benchmark::DoNotOptimize(logger.end_trial(TrialResult{}));
  }
  state.SetItemsProcessed(state.iterations() * per_trial);
}
BENCHMARK(BM_InsertSamples)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();

// The logger's share of a trial's time in the worst case: a tree of Scripted leaves (no robot,
// no physics: ticking costs almost nothing), run to completion with and without the database
// observer. The difference of the two times is the logging cost of a trial of
// `transitions_per_trial` transitions; a simulated trial spends far more time in physics.
constexpr const char* kTreeXml = R"(
  <root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main">
      <Repeat num_cycles="100">
        <Sequence>
          <Scripted name="reach" statuses="RUNNING;RUNNING;SUCCESS"/>
          <Scripted name="push" statuses="RUNNING;SUCCESS"/>
          <AlwaysSuccess/>
        </Sequence>
      </Repeat>
    </BehaviorTree>
  </root>)";

void BM_TreeTrial(benchmark::State& state) {
  const bool with_db = state.range(0) != 0;
  BenchDatabase file;
  auto database = Database::open(file.path, OpenMode::kReadWrite);
  TrialLogger logger(database, RunInfo{});
  c2f::bt::Factory factory;
  std::int64_t ticks = 0;
  for (auto _ : state) {
    c2f::bt::Tree tree = factory.create_tree_from_text(kTreeXml);
    if (with_db) {
      tree.add_observer(std::make_shared<BtTransitionLogger>(logger));
      TrialInfo info;
      info.method = "task";
      info.object = "none";
      logger.begin_trial(info);
    }
    c2f::bt::NodeStatus status = c2f::bt::NodeStatus::kRunning;
    for (int tick = 0; tick < 100000 && status == c2f::bt::NodeStatus::kRunning; ++tick, ++ticks) {
      status = tree.tick_once();
    }
    if (with_db) benchmark::DoNotOptimize(logger.end_trial(TrialResult{}));
  }
  state.counters["ticks_per_trial"] = static_cast<double>(ticks) / static_cast<double>(state.iterations());
  if (with_db) {
    state.counters["transitions_per_trial"] =
        std::stod(database.query_text("SELECT count(*) FROM transitions")) / static_cast<double>(state.iterations());
  }
}
BENCHMARK(BM_TreeTrial)->ArgName("with_db")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
