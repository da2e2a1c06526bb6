// `c2f db ...`: queries of the trial database (docs/design.md §9, issue 6). Every subcommand takes
// --db FILE (default trials.db); the queries take --json. Database errors exit 2.
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "app/registry.hpp"
#include "app/trial_tree.hpp"
#include "db/database.hpp"
#include "db/export.hpp"
#include "db/json.hpp"
#include "db/merge.hpp"
#include "db/queries.hpp"
#include "db/tables.hpp"
#include "viz/plot_trial.hpp"
#include "viz/timeline.hpp"

namespace c2f::app {
namespace {

struct DbOptions {
  std::string db_file = "trials.db";
  bool json = false;
  std::optional<std::int64_t> run_id;
  std::optional<std::string> object, method, status;
  std::int64_t trial_id = 0;
  int table = 3;
  std::string export_table = "trials";
  bool csv = false;
  std::string output;
  int size_px = 600;
  int cell_px = 300;
  int width_px = 1200;
  bool one_sided = false;
  std::optional<std::int64_t> export_trial;  ///< `db export TRIAL --btlog FILE`
  std::string btlog;
};

std::string optional_number(const std::optional<double>& value, const char* format = "{:.1f}") {
  return value ? fmt::format(fmt::runtime(format), *value) : std::string("-");
}

std::string pose_text(const std::optional<db::PlanarPoseMm>& pose) {
  if (!pose) return "-";
  return fmt::format("{:.1f};{:.1f};{:.1f}", pose->x_mm, pose->y_mm, pose->theta_deg);
}

void print_json(const nlohmann::json& json) { fmt::print("{}\n", json.dump(2)); }

void runs(db::Database& database, const DbOptions& options) {
  const auto rows = db::list_runs(database);
  if (options.json) {
    nlohmann::json json = nlohmann::json::array();
    for (const auto& run : rows) json.push_back(db::to_json(run));
    return print_json(json);
  }
  std::vector<std::vector<std::string>> cells{{"id", "started", "status", "backend", "trials", "success", "command"}};
  for (const auto& run : rows) {
    cells.push_back({std::to_string(run.id), run.started_at, run.status, run.backend, std::to_string(run.trials),
                     std::to_string(run.successes), run.command});
  }
  fmt::print("{}", db::layout_columns(cells));
}

void trials(db::Database& database, const DbOptions& options) {
  if (options.run_id) db::require_run(database, *options.run_id);
  db::TrialFilter filter;
  filter.run_id = options.run_id;
  filter.object = options.object;
  filter.method = options.method;
  filter.status = options.status;
  const auto rows = db::list_trials(database, filter);
  if (options.json) {
    nlohmann::json json = nlohmann::json::array();
    for (const auto& trial : rows) json.push_back(db::to_json(trial));
    return print_json(json);
  }
  std::vector<std::vector<std::string>> cells{{"id", "run", "#", "method", "object", "status", "err x mm", "err y mm",
                                               "err θ deg", "sim s", "ticks", "pushes", "reason"}};
  for (const auto& trial : rows) {
    cells.push_back({std::to_string(trial.id), std::to_string(trial.run_id), std::to_string(trial.info.trial_index),
                     trial.info.method, trial.info.object, db::to_string(trial.result.status),
                     optional_number(trial.result.error_x_mm), optional_number(trial.result.error_y_mm),
                     optional_number(trial.result.error_theta_deg), fmt::format("{:.2f}", trial.result.sim_time_s),
                     std::to_string(trial.result.ticks), std::to_string(trial.result.pushes), trial.result.reason});
  }
  fmt::print("{}", db::layout_columns(cells));
}

void show(db::Database& database, const DbOptions& options) {
  const db::TrialDetail detail = db::show_trial(database, options.trial_id);
  if (options.json) return print_json(db::to_json(detail));
  const db::TrialRow& trial = detail.trial;
  fmt::print("trial {} (run {}, index {}): {} {}, {}{}\n", trial.id, trial.run_id, trial.info.trial_index,
             trial.info.method, trial.info.object, db::to_string(trial.result.status),
             trial.result.reason.empty() ? "" : " — " + trial.result.reason);
  fmt::print("  initial {}  target {}  final {}  (x;y;θ mm, deg)\n", pose_text(trial.info.initial),
             pose_text(trial.info.target), pose_text(trial.result.final_pose));
  fmt::print("  error x {} mm  y {} mm  θ {} deg\n", optional_number(trial.result.error_x_mm),
             optional_number(trial.result.error_y_mm), optional_number(trial.result.error_theta_deg));
  fmt::print("  sim {:.3f} s  wall {:.3f} s  {} ticks  {} pushes  {} transitions  {} samples\n",
             trial.result.sim_time_s, trial.result.wall_time_s, trial.result.ticks, trial.result.pushes,
             detail.transitions, detail.samples);
  if (!detail.objects.empty()) {
    fmt::print("objects:\n");
    std::vector<std::vector<std::string>> cells{
        {"  #", "name", "type", "initial", "target", "final", "error x mm", "y mm", "θ deg", "in box", "moved by"}};
    for (const db::ObjectResult& o : detail.objects) {
      cells.push_back({fmt::format("  {}", o.index), o.name, o.type, pose_text(o.initial), pose_text(o.target),
                       pose_text(o.final_pose), optional_number(o.error_x_mm), optional_number(o.error_y_mm),
                       optional_number(o.error_theta_deg), o.inside_box ? (*o.inside_box ? "yes" : "NO") : "-",
                       o.moved_by.value_or("-")});
    }
    fmt::print("{}", db::layout_columns(cells));
  }
  if (!detail.skills.empty()) {
    fmt::print("skills:\n");
    std::vector<std::vector<std::string>> cells{{"  start s", "end s", "skill", "stage", "result", "path", "details"}};
    for (const auto& event : detail.skills) {
      cells.push_back({fmt::format("  {:.3f}", event.start_time_s), optional_number(event.end_time_s, "{:.3f}"),
                       event.skill, event.stage ? std::to_string(*event.stage) : "-", event.result, event.path,
                       event.details});
    }
    fmt::print("{}", db::layout_columns(cells));
  }
  if (!detail.stages.empty()) {
    fmt::print("stages:\n");
    std::vector<std::vector<std::string>> cells{
        {"  object", "stage", "from s", "to s", "samples", "sensor path mm", "object path mm"}};
    for (const auto& stage : detail.stages) {
      std::string object = "-";
      if (stage.object_index) {
        object = std::to_string(*stage.object_index);
        for (const db::ObjectResult& o : detail.objects) {
          if (o.index == *stage.object_index) object = o.name;
        }
      }
      cells.push_back({"  " + object, fmt::format("{}", stage.stage), fmt::format("{:.3f}", stage.start_time_s),
                       fmt::format("{:.3f}", stage.end_time_s), std::to_string(stage.samples),
                       fmt::format("{:.1f}", stage.ee_path_mm), fmt::format("{:.1f}", stage.object_path_mm)});
    }
    fmt::print("{}", db::layout_columns(cells));
  }
  if (!detail.localisations.empty()) {
    fmt::print("localisations:\n");
    std::vector<std::vector<std::string>> cells{{"  time s", "kind", "estimate", "truth", "error θ deg"}};
    for (const auto& row : detail.localisations) {
      const db::PlanarPoseMm estimate{row.estimate_x_mm, row.estimate_y_mm, row.estimate_theta_deg.value_or(0.0)};
      cells.push_back({fmt::format("  {:.3f}", row.time_s), row.kind, pose_text(estimate), pose_text(row.truth),
                       optional_number(row.error_theta_deg)});
    }
    fmt::print("{}", db::layout_columns(cells));
  }
}

void summary(db::Database& database, const DbOptions& options) {
  if (options.run_id) db::require_run(database, *options.run_id);
  if (options.table == 2) {
    const auto rows = db::table2_summary(database, options.run_id);
    if (!options.json) return fmt::print("{}", db::format_table2(rows));
    nlohmann::json json = nlohmann::json::array();
    for (const auto& row : rows) json.push_back(db::to_json(row));
    return print_json(json);
  }
  const auto rows = db::table3_summary(database, options.run_id);
  if (!options.json) return fmt::print("{}", db::format_table3(rows, nullptr, "paper", options.one_sided));
  nlohmann::json json = nlohmann::json::array();
  for (const auto& row : rows) json.push_back(db::to_json(row));
  print_json(json);
}

void export_rows(db::Database& database, const DbOptions& options) {
  if (!options.btlog.empty() || options.export_trial) {
    if (!options.export_trial) throw db::DbError("--btlog FILE needs the TRIAL id: c2f db export TRIAL --btlog FILE");
    if (options.btlog.empty()) throw db::DbError("a TRIAL id is exported with --btlog FILE only");
    const std::size_t n = export_trial_btlog(database, *options.export_trial, options.btlog);
    if (options.json)
      return print_json({{"trial", *options.export_trial}, {"btlog", options.btlog}, {"transitions", n}});
    return fmt::print("wrote {} (trial {}, {} transitions)\n", options.btlog, *options.export_trial, n);
  }
  if (options.run_id) db::require_run(database, *options.run_id);
  std::ofstream file;
  if (!options.output.empty()) {
    file.open(options.output);
    if (!file) throw db::DbError(fmt::format("{}: cannot write", options.output));
  }
  std::ostream& out = options.output.empty() ? std::cout : file;
  if (options.json && !options.csv) {
    out << db::export_json(database, options.export_table, options.run_id).dump(2) << "\n";
  } else {
    db::export_csv(database, options.export_table, out, options.run_id);
  }
}

void picture(const char* kind, const DbOptions& options, const cv::Mat& image) {
  viz::write_image(image, options.output);
  if (options.json) {
    print_json({{"picture", kind}, {"output", options.output}, {"width_px", image.cols}, {"height_px", image.rows}});
  } else {
    fmt::print("wrote {} ({}×{} px)\n", options.output, image.cols, image.rows);
  }
}

/// -o's check: a .png/.jpg path in an existing directory, refused before the database is opened.
CLI::Validator image_path() {
  return CLI::Validator([](std::string& path) { return viz::image_path_problem(path); }, "IMAGE");
}

using Action = void (*)(db::Database&, const DbOptions&);

/// Adds a subcommand with --db (and --json) whose callback opens the database and runs `action`.
CLI::App* add_query(CLI::App& db_cmd, CommandContext& context, const std::shared_ptr<DbOptions>& options,
                    const char* name, const char* help, Action action, db::OpenMode mode = db::OpenMode::kReadOnly) {
  CLI::App* cmd = db_cmd.add_subcommand(name, help);
  cmd->add_option("--db", options->db_file, "The trial database")->capture_default_str();
  cmd->add_flag("--json", options->json, "Machine-readable output");
  cmd->callback([options, action, mode, &context] {
    try {
      auto database = db::Database::open(options->db_file, mode);
      action(database, *options);
      context.exit_code = kExitSuccess;
    } catch (const db::DbError& e) {
      fmt::print(stderr, "c2f db: {}\n", e.what());
      context.exit_code = kExitBadInput;
    }
  });
  return cmd;
}

/// `c2f db merge OUT IN...` (db/merge.hpp, docs/cluster.md).
void add_merge_command(CLI::App& db_cmd, CommandContext& context) {
  struct MergeOptions {
    std::string out;
    std::vector<std::string> inputs;
    bool json = false;
  };
  auto o = std::make_shared<MergeOptions>();
  CLI::App* cmd =
      db_cmd.add_subcommand("merge", "Copy the runs of databases (e.g. a sweep's shards) into OUT, atomically");
  cmd->add_option("out", o->out, "The database to merge into (created if missing)")->required();
  cmd->add_option("inputs", o->inputs, "The databases to copy from")->required()->expected(1, -1);
  cmd->add_flag("--json", o->json, "Machine-readable output");
  cmd->callback([o, &context] {
    try {
      const db::MergeReport r = db::merge_databases(o->out, o->inputs);
      nlohmann::json sweep = nullptr;
      std::string sweep_text;
      if (r.sweep_command) {
        const bool complete = static_cast<int>(r.shards.size()) == r.shard_count;
        sweep = {{"command", *r.sweep_command},
                 {"shard_count", r.shard_count},
                 {"shards", r.shards},
                 {"complete", complete}};
        sweep_text = fmt::format("; sweep `{}`: shards {} of {}{}", *r.sweep_command, fmt::join(r.shards, ","),
                                 r.shard_count, complete ? " (complete)" : " (incomplete)");
      }
      if (o->json) {
        print_json({{"out", r.out_path},
                    {"runs_copied", r.runs_copied},
                    {"trials_copied", r.trials_copied},
                    {"runs", r.runs_total},
                    {"trials", r.trials_total},
                    {"sweep", sweep}});
      } else {
        fmt::print("merged {} run(s), {} trial(s) into {} (now {} runs, {} trials){}\n", r.runs_copied, r.trials_copied,
                   r.out_path, r.runs_total, r.trials_total, sweep_text);
      }
      context.exit_code = kExitSuccess;
    } catch (const db::DbError& e) {
      fmt::print(stderr, "c2f db merge: {}\n", e.what());
      context.exit_code = kExitBadInput;
    }
  });
}

/// `c2f db plot | grid | timeline`: pictures of trials.
void add_picture_commands(CLI::App& db_cmd, CommandContext& context, const std::shared_ptr<DbOptions>& options) {
  CLI::App* plot_cmd = add_query(db_cmd, context, options, "plot", "Picture of a trial: object, sensor path by stage",
                                 [](db::Database& database, const DbOptions& o) {
                                   const db::TrialRow trial = db::get_trial(database, o.trial_id);
                                   picture("plot", o,
                                           viz::render_trial(trial, db::trial_samples(database, trial.id), o.size_px,
                                                             db::trial_objects(database, trial.id)));
                                 });
  plot_cmd->add_option("trial", options->trial_id, "Trial id")->required();
  plot_cmd->add_option("-o,--output", options->output, "Image file (.png, .jpg)")->required()->check(image_path());
  plot_cmd->add_option("--size", options->size_px, "Picture size in pixels")
      ->capture_default_str()
      ->check(CLI::Range(120, 4000));

  CLI::App* grid_cmd = add_query(db_cmd, context, options, "grid", "Trial pictures of a run: objects × positions",
                                 [](db::Database& database, const DbOptions& o) {
                                   picture("grid", o, viz::render_grid(database, *o.run_id, o.method, o.cell_px));
                                 });
  grid_cmd->add_option("--run", options->run_id, "The run")->required();
  grid_cmd->add_option("--method", options->method, "Only this method (default: multi if present)");
  grid_cmd->add_option("-o,--output", options->output, "Image file (.png, .jpg)")->required()->check(image_path());
  grid_cmd->add_option("--cell", options->cell_px, "Cell size in pixels")
      ->capture_default_str()
      ->check(CLI::Range(120, 1000));

  CLI::App* timeline_cmd =
      add_query(db_cmd, context, options, "timeline", "Node states of a trial over time",
                [](db::Database& database, const DbOptions& o) {
                  const db::TrialRow trial = db::get_trial(database, o.trial_id);
                  const auto [title, detail] = viz::trial_title(trial);
                  picture("timeline", o,
                          viz::render_timeline(db::trial_transitions(database, trial.id), trial.result.sim_time_s,
                                               o.width_px, title, detail));
                });
  timeline_cmd->add_option("trial", options->trial_id, "Trial id")->required();
  timeline_cmd->add_option("-o,--output", options->output, "Image file (.png, .jpg)")->required()->check(image_path());
  timeline_cmd->add_option("--width", options->width_px, "Width in pixels")
      ->capture_default_str()
      ->check(CLI::Range(400, 8000));
}

}  // namespace

void add_db_command(CLI::App& app, CommandContext& context) {
  CLI::App* db_cmd = app.add_subcommand("db", "Query the trial database (runs, trials, tables, pictures)");
  db_cmd->require_subcommand(1);
  auto options = std::make_shared<DbOptions>();

  add_query(*db_cmd, context, options, "runs", "List the runs", runs);

  CLI::App* trials_cmd = add_query(*db_cmd, context, options, "trials", "List trials, optionally filtered", trials);
  trials_cmd->add_option("--run", options->run_id, "Only this run");
  trials_cmd->add_option("--object", options->object, "Only this object");
  trials_cmd->add_option("--method", options->method, "Only this method (coarse, single, multi, ...)");
  trials_cmd->add_option("--status", options->status, "Only this status")
      ->check(CLI::IsMember({"success", "failure", "fault", "aborted"}));

  CLI::App* show_cmd = add_query(*db_cmd, context, options, "show", "A trial, its skills, stages and errors", show);
  show_cmd->add_option("trial", options->trial_id, "Trial id")->required();

  CLI::App* summary_cmd = add_query(*db_cmd, context, options, "summary",
                                    "Table II (coarse) or III (fine: single vs multi, Welch's t-test)", summary);
  summary_cmd->add_option("--table", options->table, "2 or 3")->required()->check(CLI::IsMember({2, 3}));
  summary_cmd->add_option("--run", options->run_id, "Only this run (default: every run)");
  summary_cmd->add_flag("--one-sided", options->one_sided,
                        "Table III: p that the multi-stage error is smaller (default: two-sided)");

  CLI::App* export_cmd =
      add_query(*db_cmd, context, options, "export", "A table or view as CSV (or --json)", export_rows);
  export_cmd->add_flag("--csv", options->csv, "CSV (the default)");
  export_cmd->add_option("--table", options->export_table, "Table or view")
      ->capture_default_str()
      ->check(CLI::IsMember(db::exportable_tables()));
  export_cmd->add_option("--run", options->run_id, "Only this run");
  export_cmd->add_option("-o,--output", options->output, "Write to this file instead of stdout");
  export_cmd->add_option("trial", options->export_trial, "With --btlog: the trial to export");
  export_cmd->add_option("--btlog", options->btlog,
                         "Write the trial's tree and transitions as a Groot2 replay (.btlog)");

  add_picture_commands(*db_cmd, context, options);

  add_merge_command(*db_cmd, context);

  add_query(
      *db_cmd, context, options, "migrate", "Upgrade the database to this build's schema",
      [](db::Database& database, const DbOptions& o) {
        if (o.json) return print_json({{"db", database.path()}, {"schema_version", database.schema_version()}});
        fmt::print("{}: schema version {}\n", database.path(), database.schema_version());
      },
      db::OpenMode::kReadWrite);
}

}  // namespace c2f::app
