#include "app/run_setup.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "bt/console_logger.hpp"
#include "bt/load_error.hpp"
#include "db/bt_observer.hpp"
#include "geometry/units.hpp"

namespace c2f::app {

db::PlanarPoseMm pose_mm(const geometry::Pose2& p) {
  return {geometry::m_to_mm(p.x_m), geometry::m_to_mm(p.y_m), geometry::rad_to_deg(p.theta_rad)};
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

RunLog::RunLog(const std::string& db_file, const db::RunInfo& run) try
    : db_file_(db_file),
      database_(db::Database::open(db_file, db::OpenMode::kReadWrite)),
      logger_(std::make_unique<db::TrialLogger>(database_, run)) {
} catch (const std::exception& e) {
  throw SimBadInput{fmt::format("--db {}: {}", db_file, e.what())};
}

void RunLog::finish(const db::TrialResult& result, bool success) {
  try {
    logger_->end_trial(result);
    logger_->finish_run(success ? db::RunStatus::kFinished : db::RunStatus::kFailed);
  } catch (const std::exception& e) {
    fmt::print(stderr, "warning: --db {}: {}\n", db_file_, e.what());
  }
}

db::RunInfo run_info(const RunRequest& request, const std::string& backend) {
  db::RunInfo run;
  run.command = request.command_line;
  run.tree_file = request.tree_file;
  run.tree_xml = read_text(request.tree_file);
  run.backend = backend;
  return run;
}

std::unique_ptr<RunLog> open_run_log(const SimRunOptions& db, const db::RunInfo& run) {
  return db.no_db ? nullptr : std::make_unique<RunLog>(db.db_file, run);
}

void observe_run(bt::Tree& tree, db::TrialLogger* logger, const RunRequest& request) {
  if (logger != nullptr) tree.add_observer(std::make_shared<db::BtTransitionLogger>(*logger));
  if (request.verbose) tree.add_observer(std::make_shared<bt::ConsoleLogger>(request.json ? stderr : stdout));
}

ExecutorOptions run_executor_options(const RunRequest& request) {
  ExecutorOptions options;
  options.tick_period_s = request.tick_period_s;
  options.max_ticks =
      request.max_ticks > 0 ? request.max_ticks : static_cast<std::int64_t>(600.0 / request.tick_period_s);
  return options;
}

bt::Tree load_run_tree(bt::Factory& factory, const std::string& tree_file) {
  try {
    return factory.create_tree_from_file(tree_file);
  } catch (const bt::LoadError& e) {
    throw SimBadInput{e.what()};
  }
}

void write_blackboard(bt::Tree& tree, const std::vector<std::pair<std::string, std::string>>& entries,
                      const std::string& where) {
  for (const auto& [key, value] : entries) {
    try {
      tree.root_blackboard()->set_from_string(key, value);
    } catch (const std::exception& e) {
      throw SimBadInput{fmt::format("{} {}={}: {}", where, key, value, e.what())};
    }
  }
}

}  // namespace c2f::app
