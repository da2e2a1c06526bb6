#pragma once
// The --json report of `c2f experiment`:
//   {"run": N | null, "wall_time_s": .., "rows": [{"object", "method", "n", "successes",
//    "x_mm": [mean, std], "y_mm": [mean, std], "theta_deg": [mean, std] | null, "p_x", "p_y"}]}
// computed from the run's rows in the database with the same db:: functions as the printed
// table: one row per object and method (method "coarse" for Table II). n counts the trials the
// statistics are over (Table III: success or failure with a final pose; Table II: coarse
// estimates); successes the run's trials of that object and method with status success.
// p_x / p_y: Welch's test single vs multi of that object (null when undefined or coarse).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "db/database.hpp"
#include "db/queries.hpp"

namespace c2f::app::experiment {

/// The filter selecting every trial of `run_id`.
db::TrialFilter run_filter(std::int64_t run_id);

/// `run_label` is what "run" says (null for a run not kept: --no-db).
nlohmann::ordered_json results_json(db::Database& database, std::int64_t run_id, bool coarse,
                                    const std::vector<std::string>& objects, const std::vector<std::string>& methods,
                                    bool one_sided, std::optional<std::int64_t> run_label, double wall_time_s);

}  // namespace c2f::app::experiment
