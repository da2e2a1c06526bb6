#pragma once
// "Did you mean ...?" suggestions for load errors (internal to c2f_bt).
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace c2f::bt {

/// Levenshtein distance (insert, delete, substitute each cost 1), case-sensitive.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `word` when it is close enough to be a plausible typo (distance
/// at most max(2, |word| / 3), or equal ignoring case); ties go to the first candidate.
std::optional<std::string> closest_name(std::string_view word, const std::vector<std::string>& candidates);

/// "; did you mean 'X'?" or "".
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace c2f::bt
