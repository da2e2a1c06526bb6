#pragma once
// Helpers shared by the db tests: a scratch folder per test and a small example database.
#include <cstdint>
#include <filesystem>
#include <string>

#include "db/database.hpp"
#include "db/trial_logger.hpp"

namespace c2f::db::testing {

/// A fresh empty folder under the system temp folder, removed by the destructor.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

/// The bytes of a file (for "nothing changed" checks).
std::string read_bytes(const std::string& path);

/// Writes one run: objects cuboid and hexagon × methods single and multi × 3 trials each
/// (trial_index 0..11), with the error values listed in example_db.cpp, 4 transitions and
/// 6 samples (stages 1, 1, 2, 2, 3, 3) per trial, one coarse localisation per trial, one
/// skill event per trial. Returns the run id.
std::int64_t write_example_run(Database& database);

/// A trial of `transitions` transitions and `samples` samples whose counts are recorded in
/// ticks and pushes (so readers can check completeness).
void log_counted_trial(TrialLogger& logger, int trial_index, int transitions, int samples);

/// The sweep command of the example shards.
inline constexpr const char* kExampleSweep = "c2f experiment fine --objects cuboid,hexagon --trials 3";

/// What the example shard's run row says (write_example_shard).
struct ShardOptions {
  std::string sweep = kExampleSweep;
  std::string trees = "0123456789abcdef";
  std::string status = "finished";
  std::string version;  ///< empty: as written
};

/// The example run (12 trials) cut down to shard k of n in a new database at `path`: trial i
/// when i mod n == k - 1, its run row marked as `c2f experiment --shard k/n` writes it.
void write_example_shard(const std::string& path, int k, int n, const ShardOptions& options = {});

}  // namespace c2f::db::testing
