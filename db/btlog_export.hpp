#pragma once
// What the database holds for replaying a trial in Groot2 (`c2f db export TRIAL --btlog FILE`,
// docs/groot.md) and for colouring a tree picture by a trial (`c2f tree --trial`): the tree the
// trial's run loaded, its start time, and the nodes' last statuses. The .btlog itself is
// written by groot/btlog.hpp from these and trial_transitions().
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "db/database.hpp"
#include "db/records.hpp"

namespace c2f::db {

struct TrialTree {
  std::int64_t trial_id = 0;
  std::int64_t run_id = 0;
  std::string tree_file;           ///< as the run recorded it ("" when none)
  std::string tree_xml;            ///< the file's text when the run started ("" when not recorded)
  std::int64_t started_at_us = 0;  ///< the run's start, µs since the Unix epoch (0 if unknown)
};

/// Throws DbError naming the trial when there is no trial `trial_id`.
TrialTree trial_tree(Database& database, std::int64_t trial_id);

/// "2026-12-16T14:05:00Z" as µs since the Unix epoch; nullopt for any other text.
std::optional<std::int64_t> parse_utc_iso8601_us(const std::string& text);

/// For every node path in `transitions`: the last status other than IDLE it reached (what it
/// finished with, or RUNNING when it was halted). Nodes only ever IDLE are left out.
std::map<std::string, std::string> final_statuses(const std::vector<TransitionRow>& transitions);

}  // namespace c2f::db
