#pragma once
// JSON forms of the query results (`c2f db ... --json`). Units as in the database.
#include <nlohmann/json.hpp>

#include "db/queries.hpp"

namespace c2f::db {

nlohmann::json to_json(const PlanarPoseMm& pose);
nlohmann::json to_json(const RunRow& run);
nlohmann::json to_json(const TrialRow& trial);
nlohmann::json to_json(const TrialDetail& detail);

}  // namespace c2f::db
