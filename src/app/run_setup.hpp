#pragma once
// What every `c2f run` backend (sim, mg400) sets up the same way before ticking: the run's
// database log, the tree with the skills, the root blackboard's entries, and the conversions to
// the database's units. Bad input throws SimBadInput naming the file or option.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "app/sim_backend.hpp"
#include "bt/factory.hpp"
#include "db/database.hpp"
#include "db/records.hpp"
#include "db/trial_logger.hpp"
#include "geometry/pose.hpp"

namespace c2f::app {

/// A planar pose in the database's units: mm, mm, degrees.
db::PlanarPoseMm pose_mm(const geometry::Pose2& pose);

/// The whole text of `path` (empty when it cannot be read: the caller has read it already).
std::string read_text(const std::string& path);

/// The trial database of one `c2f run`, opened on `db_file` with a new run row for `run`.
/// Built in place (the logger refers to the database); throws SimBadInput "--db FILE: ...".
class RunLog {
 public:
  RunLog(const std::string& db_file, const db::RunInfo& run);
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  db::TrialLogger& logger() { return *logger_; }
  /// Ends the trial with `result` and the run as finished (`success`) or failed. A database error
  /// here is a warning on stderr: the task has already run, and its outcome is printed anyway.
  void finish(const db::TrialResult& result, bool success);

 private:
  std::string db_file_;
  db::Database database_;
  std::unique_ptr<db::TrialLogger> logger_;
};

/// The tree in `tree_file`, built by `factory`; a load error becomes SimBadInput.
bt::Tree load_run_tree(bt::Factory& factory, const std::string& tree_file);

/// Writes KEY=VALUE `entries` to the root blackboard in order; `where` names their source in the
/// error ("--set", "scene.xml: <Blackboard>").
void write_blackboard(bt::Tree& tree, const std::vector<std::pair<std::string, std::string>>& entries,
                      const std::string& where);

}  // namespace c2f::app
