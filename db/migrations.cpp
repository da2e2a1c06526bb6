#include "db/migrations.hpp"

#include <fmt/format.h>

#include <charconv>

#include "db/db_error.hpp"
#include "db/schema_sql.hpp"

namespace c2f::db {

std::vector<Migration> parse_migrations(std::string_view sql_text) {
  constexpr std::string_view kMarker = "-- @migration ";
  std::vector<Migration> steps;
  std::size_t line_start = 0;
  int line_number = 1;
  while (line_start < sql_text.size()) {
    std::size_t line_end = sql_text.find('\n', line_start);
    if (line_end == std::string_view::npos) line_end = sql_text.size();
    const std::string_view line = sql_text.substr(line_start, line_end - line_start);
    if (line.starts_with(kMarker)) {
      const std::string_view number = line.substr(kMarker.size());
      int version = 0;
      const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), version);
      if (error != std::errc{} || static_cast<std::size_t>(version) != steps.size() + 1) {
        throw DbError(
            fmt::format("schema.sql:{}: migration marker '{}' is not version {}", line_number, line, steps.size() + 1));
      }
      (void)end;
      steps.push_back({version, {}});
    } else if (!steps.empty()) {
      steps.back().sql.append(line);
      steps.back().sql.push_back('\n');
    }
    line_start = line_end + 1;
    ++line_number;
  }
  return steps;
}

const std::vector<Migration>& builtin_migrations() {
  static const std::vector<Migration> steps = parse_migrations(generated::kSchemaSql);
  return steps;
}

int latest_schema_version() { return static_cast<int>(builtin_migrations().size()); }

}  // namespace c2f::db
