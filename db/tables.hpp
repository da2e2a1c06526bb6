#pragma once
// The paper's Table II (coarse localisation) and Table III (fine phase, single- vs
// multi-stage) computed from the database views, and laid out as the paper prints them.
// The layout functions take the rows to print, and optionally a second set (e.g. the paper's
// numbers, issue 7) printed on a line under each object.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "db/database.hpp"
#include "stats/stats.hpp"

namespace c2f::db {

/// Absolute errors of one object's coarse localisations.
struct Table2Row {
  std::string object;
  stats::MeanStd x_mm, y_mm;
  std::optional<stats::MeanStd> theta_deg;  ///< nullopt: orientation not defined (N/A)
};

/// Absolute final errors of one method on one object.
struct MethodErrors {
  stats::MeanStd x_mm, y_mm;
  std::optional<stats::MeanStd> theta_deg;  ///< nullopt: no trial had a defined θ error (N/A)
};

struct Table3Row {
  std::string object;
  std::optional<MethodErrors> single, multi;
  /// Welch's t-test single vs multi (a = single, b = multi). nullopt when undefined.
  std::optional<stats::WelchResult> x_test, y_test;
  /// The vision-only baseline (method "vision", trees/vision_only.xml), when the run has it, and
  /// Welch's t-test vision vs multi (a = vision, b = multi).
  std::optional<MethodErrors> vision;
  std::optional<stats::WelchResult> vision_x_test, vision_y_test;
};

/// Objects in order of their first trial. `run_id` restricts to one run.
std::vector<Table2Row> table2_summary(Database& database, std::optional<std::int64_t> run_id = std::nullopt);
std::vector<Table3Row> table3_summary(Database& database, std::optional<std::int64_t> run_id = std::nullopt);

/// "1.3 ± 0.9", "0.025 ± 0.013": at the precision the data has (stats::display_decimals).
std::string format_mean_std(const stats::MeanStd& value);
/// "0.0007" with four decimals, "< 0.0001" below that, "N/A" when absent.
std::string format_p_value(std::optional<double> p);

/// The tables as text. `reference` rows (matched by object name) are printed under ours,
/// labelled `reference_label`.
std::string format_table2(const std::vector<Table2Row>& rows, const std::vector<Table2Row>* reference = nullptr,
                          std::string_view reference_label = "paper");
/// `one_sided`: print p that the multi-stage error is smaller (the paper's wording) instead
/// of the two-sided p. When a row of `rows` has the vision-only method, each error group gets a
/// Vision-only column and a second p-value (vision vs multi); otherwise the paper's layout.
std::string format_table3(const std::vector<Table3Row>& rows, const std::vector<Table3Row>* reference = nullptr,
                          std::string_view reference_label = "paper", bool one_sided = false);

nlohmann::json to_json(const stats::MeanStd& value);
nlohmann::json to_json(const Table2Row& row);
nlohmann::json to_json(const Table3Row& row);

/// Pads `cells` into aligned columns (by UTF-8 code points), two spaces apart. Rows may be
/// shorter than others.
std::string layout_columns(const std::vector<std::vector<std::string>>& rows);

}  // namespace c2f::db
