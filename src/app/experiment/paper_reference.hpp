#pragma once
// The paper's Table II (coarse localisation) and Table III (fine phase) numbers, as rows of the
// database's table types, so they print beside ours with db::format_table2/3.
//
// Objects are matched by catalogue name. The simulated set (cuboid, hexagon, octagon) takes the
// paper's simulation rows; the real-set analogues (glass_jar, apple, can) its real-world rows.
// The paper prints "< 0.0001" for its smallest p-values; those are stored as 0.00005 so they
// print the same way. The paper's θ for the single-stage method is N/A (uncontrolled).
#include <string>
#include <vector>

#include "db/tables.hpp"

namespace c2f::app::experiment {

/// Table II rows for `objects` that the paper reports (others are left out), in that order.
std::vector<db::Table2Row> paper_table2(const std::vector<std::string>& objects);
/// Table III rows for `objects` that the paper reports (others are left out), in that order.
/// Both p-value fields of each test carry the paper's (one-sided) p.
std::vector<db::Table3Row> paper_table3(const std::vector<std::string>& objects);

/// A line saying which of the paper's rows stand beside `objects` (simulation / real world).
std::string paper_reference_note(const std::vector<std::string>& objects);

}  // namespace c2f::app::experiment
