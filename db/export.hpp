#pragma once
// Export of a table or view of the trial database as CSV (RFC 4180) or JSON.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "db/database.hpp"

namespace c2f::db {

/// The tables and views that can be exported.
const std::vector<std::string>& exportable_tables();

/// Writes every row of `table` (header first) as CSV; NULL is an empty field. `run_id`
/// restricts to one run. Throws DbError if `table` is not in exportable_tables().
void export_csv(Database& database, const std::string& table, std::ostream& out,
                std::optional<std::int64_t> run_id = std::nullopt);
/// The same rows as a JSON array of objects (NULL → null).
nlohmann::json export_json(Database& database, const std::string& table,
                           std::optional<std::int64_t> run_id = std::nullopt);

/// Quotes a CSV field when it holds a comma, quote, CR or LF.
std::string csv_field(const std::string& text);

}  // namespace c2f::db
