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

}  // namespace c2f::db::testing
