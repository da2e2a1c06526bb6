#include "app/experiment/friction_sweep.hpp"

#include <fmt/format.h>

#include <chrono>

#include "db/tables.hpp"

namespace c2f::app::experiment {

namespace {
std::string mean_text(const nlohmann::ordered_json& pair) {
  return pair.is_array() ? fmt::format("{:.2f}", pair[0].get<double>()) : "N/A";
}
}  // namespace

int run_friction_sweep(const ExperimentOptions& options) {
  if (options.protocol != Protocol::kFine) throw ExperimentBadInput{"--friction-sweep: only for `experiment fine`"};
  if (options.friction) throw ExperimentBadInput{"--friction: not with --friction-sweep (it sets each corner)"};
  if (!options.shard.empty() || !options.slurm_dir.empty()) {
    throw ExperimentBadInput{"--friction-sweep: not with --shard or --slurm (run --friction TABLE,SENSOR per corner)"};
  }
  if (options.resume || options.max_trials > 0) {
    throw ExperimentBadInput{
        "--friction-sweep: not with --resume or --max-trials (run --friction TABLE,SENSOR per corner)"};
  }
  const auto wall_start = std::chrono::steady_clock::now();
  ExperimentOptions o = options;
  o.friction_sweep = false;
  if (o.trials == -1) o.trials = 10;

  nlohmann::ordered_json corners = nlohmann::ordered_json::array();
  std::vector<std::vector<std::string>> cells{
      {"table µ", "sensor µ", "object", "method", "success", "|x| mm", "|y| mm", "|θ| °", "meets", "run"}};
  int failing = 0;
  for (const FrictionCorner& corner : friction_corners()) {
    o.friction = corner;
    nlohmann::ordered_json result;
    run_experiment(o, &result);
    nlohmann::ordered_json entry{{"table_friction", corner.first},
                                 {"sensor_friction", corner.second},
                                 {"run", result["run"]},
                                 {"realism", result["realism"]},
                                 {"rows", nlohmann::ordered_json::array()}};
    for (nlohmann::ordered_json row : result["rows"]) {
      const int successes = row["successes"].get<int>();
      const bool has_errors = row["x_mm"].is_array() && row["y_mm"].is_array();
      const std::optional<double> theta =
          row["theta_deg"].is_array() ? std::optional(row["theta_deg"][0].get<double>()) : std::nullopt;
      const bool meets = has_errors && meets_friction_acceptance(successes, o.trials, row["x_mm"][0].get<double>(),
                                                                 row["y_mm"][0].get<double>(), theta);
      if (!meets) ++failing;
      row["trials"] = o.trials;
      row["meets_acceptance"] = meets;
      cells.push_back({fmt::format("{}", corner.first), fmt::format("{}", corner.second),
                       row["object"].get<std::string>(), row["method"].get<std::string>(),
                       fmt::format("{}/{}", successes, o.trials), mean_text(row["x_mm"]), mean_text(row["y_mm"]),
                       mean_text(row["theta_deg"]), meets ? "yes" : "no",
                       result["run"].is_null() ? "-" : fmt::format("{}", result["run"].get<std::int64_t>())});
      entry["rows"].push_back(std::move(row));
    }
    corners.push_back(std::move(entry));
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (o.json) {
    nlohmann::ordered_json out{{"corners", corners}, {"wall_time_s", wall_s}};
    fmt::print("{}\n", out.dump());
    return 0;
  }
  fmt::print(
      "Friction sweep: {} trials per object, method and corner (object-table x sensor friction); "
      "acceptance: >= 95 % success, mean |x|, |y| <= 3 mm, |θ| <= 2.5°\n{}",
      o.trials, db::layout_columns(cells));
  fmt::print("{} of {} rows meet the acceptance; {:.1f} s wall\n", cells.size() - 1 - static_cast<std::size_t>(failing),
             cells.size() - 1, wall_s);
  return 0;
}

}  // namespace c2f::app::experiment
