#include "db/tables.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

namespace c2f::db {

using stats::display_decimals;
using stats::mean_std;
using stats::MeanStd;
using stats::welch_t_test;
using stats::WelchResult;

namespace {

struct ErrorColumns {
  std::vector<double> x, y, theta;
};

std::optional<MeanStd> optional_mean_std(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  return mean_std(values);
}

std::size_t utf8_width(std::string_view text) {
  return static_cast<std::size_t>(
      std::count_if(text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

std::string cell(const std::optional<MeanStd>& value) { return value ? format_mean_std(*value) : "N/A"; }

template <typename Row>
const Row* find_object(const std::vector<Row>* rows, const std::string& object) {
  if (rows == nullptr) return nullptr;
  const auto it = std::find_if(rows->begin(), rows->end(), [&](const Row& row) { return row.object == object; });
  return it == rows->end() ? nullptr : &*it;
}

std::optional<double> p_of(const std::optional<WelchResult>& test, bool one_sided) {
  if (!test) return std::nullopt;
  return one_sided ? test->p_a_greater : test->p_two_sided;
}

}  // namespace

std::vector<Table2Row> table2_summary(Database& database, std::optional<std::int64_t> run_id) {
  Statement select = database.prepare(
      "SELECT object, abs_error_x_mm, abs_error_y_mm, abs_error_theta_deg, trial_id FROM table2 "
      "WHERE (?1 IS NULL OR run_id = ?1) ORDER BY trial_id");
  select.bind(1, run_id);
  std::vector<std::string> order;
  std::map<std::string, ErrorColumns> columns;
  while (select.step()) {
    const std::string object = select.column_text(0);
    if (!columns.contains(object)) order.push_back(object);
    ErrorColumns& errors = columns[object];
    errors.x.push_back(select.column_double(1));
    errors.y.push_back(select.column_double(2));
    if (!select.is_null(3)) errors.theta.push_back(select.column_double(3));
  }
  std::vector<Table2Row> rows;
  for (const std::string& object : order) {
    const ErrorColumns& errors = columns[object];
    rows.push_back({object, mean_std(errors.x), mean_std(errors.y), optional_mean_std(errors.theta)});
  }
  return rows;
}

std::vector<Table3Row> table3_summary(Database& database, std::optional<std::int64_t> run_id) {
  Statement select = database.prepare(
      "SELECT object, method, abs_error_x_mm, abs_error_y_mm, abs_error_theta_deg FROM table3 "
      "WHERE (?1 IS NULL OR run_id = ?1) ORDER BY trial_id");
  select.bind(1, run_id);
  std::vector<std::string> order;
  std::map<std::pair<std::string, std::string>, ErrorColumns> columns;
  while (select.step()) {
    const std::string object = select.column_text(0);
    if (std::find(order.begin(), order.end(), object) == order.end()) order.push_back(object);
    ErrorColumns& errors = columns[{object, select.column_text(1)}];
    errors.x.push_back(select.column_double(2));
    errors.y.push_back(select.column_double(3));
    if (!select.is_null(4)) errors.theta.push_back(select.column_double(4));
  }
  const auto method_errors = [&](const std::string& object, const char* method) -> std::optional<MethodErrors> {
    const auto it = columns.find({object, method});
    if (it == columns.end()) return std::nullopt;
    return MethodErrors{mean_std(it->second.x), mean_std(it->second.y), optional_mean_std(it->second.theta)};
  };
  std::vector<Table3Row> rows;
  for (const std::string& object : order) {
    Table3Row row;
    row.object = object;
    row.single = method_errors(object, "single");
    row.multi = method_errors(object, "multi");
    const auto single = columns.find({object, "single"});
    const auto multi = columns.find({object, "multi"});
    if (single != columns.end() && multi != columns.end()) {
      row.x_test = welch_t_test(single->second.x, multi->second.x);
      row.y_test = welch_t_test(single->second.y, multi->second.y);
    }
    row.vision = method_errors(object, "vision");
    const auto vision = columns.find({object, "vision"});
    if (vision != columns.end() && multi != columns.end()) {
      row.vision_x_test = welch_t_test(vision->second.x, multi->second.x);
      row.vision_y_test = welch_t_test(vision->second.y, multi->second.y);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string format_mean_std(const MeanStd& value) {
  const int decimals = display_decimals(value);
  return fmt::format("{:.{}f} ± {:.{}f}", value.mean, decimals, value.std, decimals);
}

std::string format_p_value(std::optional<double> p) {
  if (!p) return "N/A";
  if (*p < 1e-4) return "< 0.0001";
  return fmt::format("{:.4f}", *p);
}

std::string layout_columns(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> widths;
  for (const auto& row : rows) {
    if (widths.size() < row.size()) widths.resize(row.size(), 0);
    for (std::size_t i = 0; i < row.size(); ++i) widths[i] = std::max(widths[i], utf8_width(row[i]));
  }
  std::string text;
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t i = 0; i < row.size(); ++i) {
      line += row[i];
      if (i + 1 < row.size()) line += std::string(widths[i] - utf8_width(row[i]) + 2, ' ');
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    text += line + "\n";
  }
  return text;
}

std::string format_table2(const std::vector<Table2Row>& rows, const std::vector<Table2Row>* reference,
                          std::string_view reference_label) {
  std::vector<std::vector<std::string>> cells{{"Object", "n", "x (mm)", "y (mm)", "θ (degrees)"}};
  for (const Table2Row& row : rows) {
    cells.push_back({row.object, std::to_string(row.x_mm.n), format_mean_std(row.x_mm), format_mean_std(row.y_mm),
                     cell(row.theta_deg)});
    if (const Table2Row* other = find_object(reference, row.object)) {
      cells.push_back({fmt::format("  {}", reference_label), std::to_string(other->x_mm.n),
                       format_mean_std(other->x_mm), format_mean_std(other->y_mm), cell(other->theta_deg)});
    }
  }
  return "Table II. Mean and standard deviation of pose absolute error in the coarse phase\n" + layout_columns(cells);
}

namespace {
/// Table III with the vision-only column: per error, single, vision-only, multi, then p single
/// vs multi and p vision vs multi.
/// Appends each object's row, followed by its reference row (labelled `reference_label`) when
/// `reference` has that object.
template <typename RowCells>
void append_object_rows(std::vector<std::vector<std::string>>& cells, const std::vector<Table3Row>& rows,
                        const std::vector<Table3Row>* reference, std::string_view reference_label,
                        const RowCells& row_cells) {
  for (const Table3Row& row : rows) {
    cells.push_back(row_cells(row.object, row));
    if (const Table3Row* other = find_object(reference, row.object)) {
      cells.push_back(row_cells(fmt::format("  {}", reference_label), *other));
    }
  }
}

std::string format_table3_with_vision(const std::vector<Table3Row>& rows, const std::vector<Table3Row>* reference,
                                      std::string_view reference_label, bool one_sided) {
  const auto count = [](const std::optional<MethodErrors>& e) { return e ? e->x_mm.n : 0; };
  const auto method_cell = [](const std::optional<MethodErrors>& errors, auto field) -> std::string {
    return errors ? cell(field(*errors)) : "N/A";
  };
  const auto x = [](const MethodErrors& e) { return std::optional<MeanStd>(e.x_mm); };
  const auto y = [](const MethodErrors& e) { return std::optional<MeanStd>(e.y_mm); };
  const auto theta = [](const MethodErrors& e) { return e.theta_deg; };
  const auto row_cells = [&](const std::string& label, const Table3Row& row) {
    return std::vector<std::string>{label,
                                    fmt::format("{}/{}/{}", count(row.single), count(row.vision), count(row.multi)),
                                    method_cell(row.single, x),
                                    method_cell(row.vision, x),
                                    method_cell(row.multi, x),
                                    format_p_value(p_of(row.x_test, one_sided)),
                                    format_p_value(p_of(row.vision_x_test, one_sided)),
                                    method_cell(row.single, y),
                                    method_cell(row.vision, y),
                                    method_cell(row.multi, y),
                                    format_p_value(p_of(row.y_test, one_sided)),
                                    format_p_value(p_of(row.vision_y_test, one_sided)),
                                    method_cell(row.single, theta),
                                    method_cell(row.vision, theta),
                                    method_cell(row.multi, theta)};
  };
  std::vector<std::vector<std::string>> cells{{"", "", "x error (mm)", "", "", "", "", "y error (mm)", "", "", "", "",
                                               "θ (degrees)", "", ""},
                                              {"Object", "n (s/v/m)", "Single-stage", "Vision-only", "Multi-stage",
                                               "p (s/m)", "p (v/m)", "Single-stage", "Vision-only", "Multi-stage",
                                               "p (s/m)", "p (v/m)", "Single-stage", "Vision-only", "Multi-stage"}};
  append_object_rows(cells, rows, reference, reference_label, row_cells);
  return fmt::format(
             "Table III. Mean and standard deviation of pose absolute error in the fine phase "
             "(p: Welch's t-test, {}; s/m single vs multi, v/m vision-only vs multi)\n",
             one_sided ? "one-sided, multi-stage error smaller" : "two-sided") +
         layout_columns(cells);
}
}  // namespace

std::string format_table3(const std::vector<Table3Row>& rows, const std::vector<Table3Row>* reference,
                          std::string_view reference_label, bool one_sided) {
  if (std::any_of(rows.begin(), rows.end(), [](const Table3Row& r) { return r.vision.has_value(); })) {
    return format_table3_with_vision(rows, reference, reference_label, one_sided);
  }
  const auto n_text = [](const Table3Row& row) {
    return fmt::format("{}/{}", row.single ? row.single->x_mm.n : 0, row.multi ? row.multi->x_mm.n : 0);
  };
  const auto method_cells = [](const std::optional<MethodErrors>& errors, auto field) -> std::string {
    if (!errors) return "N/A";
    return cell(field(*errors));
  };
  const auto x = [](const MethodErrors& e) { return std::optional<MeanStd>(e.x_mm); };
  const auto y = [](const MethodErrors& e) { return std::optional<MeanStd>(e.y_mm); };
  const auto theta = [](const MethodErrors& e) { return e.theta_deg; };
  const auto row_cells = [&](const std::string& label, const Table3Row& row) {
    return std::vector<std::string>{label,
                                    n_text(row),
                                    method_cells(row.single, x),
                                    method_cells(row.multi, x),
                                    format_p_value(p_of(row.x_test, one_sided)),
                                    method_cells(row.single, y),
                                    method_cells(row.multi, y),
                                    format_p_value(p_of(row.y_test, one_sided)),
                                    method_cells(row.single, theta),
                                    method_cells(row.multi, theta)};
  };
  std::vector<std::vector<std::string>> cells{{"", "", "x error (mm)", "", "", "y error (mm)", "", "", "θ (degrees)",
                                               ""},
                                              {"Object", "n (s/m)", "Single-stage", "Multi-stage", "p-value",
                                               "Single-stage", "Multi-stage", "p-value", "Single-stage",
                                               "Multi-stage"}};
  append_object_rows(cells, rows, reference, reference_label, row_cells);
  return fmt::format(
             "Table III. Mean and standard deviation of pose absolute error in the fine phase "
             "(p: Welch's t-test, {})\n",
             one_sided ? "one-sided, multi-stage error smaller" : "two-sided") +
         layout_columns(cells);
}

nlohmann::json to_json(const MeanStd& value) { return {{"n", value.n}, {"mean", value.mean}, {"std", value.std}}; }

nlohmann::json to_json(const Table2Row& row) {
  return {{"object", row.object},
          {"x_mm", to_json(row.x_mm)},
          {"y_mm", to_json(row.y_mm)},
          {"theta_deg", row.theta_deg ? to_json(*row.theta_deg) : nlohmann::json(nullptr)}};
}

nlohmann::json to_json(const Table3Row& row) {
  const auto method = [](const std::optional<MethodErrors>& errors) -> nlohmann::json {
    if (!errors) return nullptr;
    return {{"x_mm", to_json(errors->x_mm)},
            {"y_mm", to_json(errors->y_mm)},
            {"theta_deg", errors->theta_deg ? to_json(*errors->theta_deg) : nlohmann::json(nullptr)}};
  };
  const auto test = [](const std::optional<WelchResult>& result) -> nlohmann::json {
    if (!result) return nullptr;
    return {{"t", result->t},
            {"dof", result->dof},
            {"p_two_sided", result->p_two_sided},
            {"p_single_greater", result->p_a_greater}};
  };
  nlohmann::json out{{"object", row.object},
                     {"single", method(row.single)},
                     {"multi", method(row.multi)},
                     {"x_test", test(row.x_test)},
                     {"y_test", test(row.y_test)}};
  if (row.vision) {
    out["vision"] = method(row.vision);
    out["vision_x_test"] = test(row.vision_x_test);
    out["vision_y_test"] = test(row.vision_y_test);
  }
  return out;
}

}  // namespace c2f::db
