#include "db/export.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace c2f::db {
namespace {

/// The SELECT for `table`, with ?1 the optional run id.
std::string select_sql(const std::string& table) {
  const auto& known = exportable_tables();
  if (std::find(known.begin(), known.end(), table) == known.end()) {
    throw DbError(fmt::format("--table '{}': expected one of {}", table, fmt::join(known, ", ")));
  }
  if (table == "runs") return "SELECT * FROM runs WHERE (?1 IS NULL OR id = ?1) ORDER BY id";
  if (table == "trials") return "SELECT * FROM trials WHERE (?1 IS NULL OR run_id = ?1) ORDER BY id";
  if (table == "table2" || table == "table3") {
    return fmt::format("SELECT * FROM {} WHERE (?1 IS NULL OR run_id = ?1) ORDER BY trial_id", table);
  }
  if (table == "trial_objects") {
    return "SELECT * FROM trial_objects WHERE (?1 IS NULL OR trial_id IN (SELECT id FROM trials WHERE run_id = ?1)) "
           "ORDER BY trial_id, object_index";
  }
  if (table.starts_with("table")) {
    return fmt::format("SELECT * FROM {} WHERE (?1 IS NULL OR run_id = ?1) ORDER BY 1, 2", table);
  }
  return fmt::format(
      "SELECT * FROM {} WHERE (?1 IS NULL OR trial_id IN (SELECT id FROM trials WHERE run_id = ?1)) "
      "ORDER BY trial_id, seq",
      table);
}

}  // namespace

const std::vector<std::string>& exportable_tables() {
  static const std::vector<std::string> tables{"runs",          "trials",        "transitions",   "skill_events",
                                               "localisations", "samples",       "trial_objects", "table2",
                                               "table3",        "table2_by_run", "table3_by_run"};
  return tables;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

void export_csv(Database& database, const std::string& table, std::ostream& out, std::optional<std::int64_t> run_id) {
  Statement select = database.prepare(select_sql(table));
  select.bind(1, run_id);
  for (int i = 0; i < select.column_count(); ++i) out << (i ? "," : "") << csv_field(select.column_name(i));
  out << "\n";
  while (select.step()) {
    for (int i = 0; i < select.column_count(); ++i) {
      if (i) out << ",";
      if (!select.is_null(i)) out << csv_field(select.column_text(i));
    }
    out << "\n";
  }
}

nlohmann::json export_json(Database& database, const std::string& table, std::optional<std::int64_t> run_id) {
  Statement select = database.prepare(select_sql(table));
  select.bind(1, run_id);
  nlohmann::json rows = nlohmann::json::array();
  while (select.step()) {
    nlohmann::json row = nlohmann::json::object();
    for (int i = 0; i < select.column_count(); ++i) {
      const std::string name = select.column_name(i);
      switch (sqlite3_column_type(select.raw(), i)) {
        case SQLITE_NULL: row[name] = nullptr; break;
        case SQLITE_INTEGER: row[name] = select.column_int(i); break;
        case SQLITE_FLOAT: row[name] = select.column_double(i); break;
        default: row[name] = select.column_text(i); break;
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace c2f::db
