#pragma once
// A trial's outcome as bytes, for the pipe from a worker process to the parent (parallel_runner).
// Every field of every row is carried; numbers travel as their machine bytes, so a decoded
// outcome is bit for bit the one encoded (no text round trip). Both ends are the same binary on
// the same machine, so the encoding has no version and no byte-order marks.
#include <string>
#include <string_view>

#include "app/experiment/trial_runner.hpp"

namespace c2f::app::experiment {

std::string encode_outcome(const TrialOutcome& outcome);

/// The inverse of encode_outcome. Throws std::runtime_error when `bytes` is not exactly one
/// encoding (truncated, or bytes left over).
TrialOutcome decode_outcome(std::string_view bytes);

}  // namespace c2f::app::experiment
