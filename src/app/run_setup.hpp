#pragma once
// What every `c2f run` backend (sim, mg400) sets up the same way before ticking: the run's
// database log, the tree with the skills, the root blackboard's entries, and the conversions to
// the database's units. Bad input throws SimBadInput naming the file or option.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "app/executor.hpp"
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

/// The run row of `request` on `backend` ("sim", "mg400"): command, tree file and its text.
db::RunInfo run_info(const RunRequest& request, const std::string& backend);

/// The run's database per --db / --no-db (`db`), with the run row `run`; null with --no-db.
/// Open it only once every input is valid, so a refused command writes nothing.
std::unique_ptr<RunLog> open_run_log(const SimRunOptions& db, const db::RunInfo& run);

/// Adds the run's observers to `tree`: its transitions to `logger` (when not null), and the
/// console log with --verbose (to stderr when stdout carries --json).
void observe_run(bt::Tree& tree, db::TrialLogger* logger, const RunRequest& request);

/// The tick loop of `request`: its period, and its --max-ticks or else 10 simulated minutes.
ExecutorOptions run_executor_options(const RunRequest& request);

/// The tree in `tree_file`, built by `factory`; a load error becomes SimBadInput.
bt::Tree load_run_tree(bt::Factory& factory, const std::string& tree_file);

/// Writes KEY=VALUE `entries` to the root blackboard in order; `where` names their source in the
/// error ("--set", "scene.xml: <Blackboard>").
void write_blackboard(bt::Tree& tree, const std::vector<std::pair<std::string, std::string>>& entries,
                      const std::string& where);

}  // namespace c2f::app
