#pragma once
// Runs the trials of a plan on `jobs` threads and hands each outcome to `deliver` on the
// calling thread, in plan order (trial i is delivered only after trials 0..i-1), so the
// database sees the same sequence whatever `jobs` is. Each trial builds all it needs itself
// (trial_runner.hpp); the workers share only read-only inputs.
#include <functional>
#include <vector>

#include "app/experiment/trial_runner.hpp"

namespace c2f::app::experiment {

/// Runs one trial: pure in its inputs, callable from any thread.
using TrialFunction = std::function<TrialOutcome(const TrialSpec&)>;
/// Receives trial outcomes in plan order on the calling thread. An exception thrown here stops
/// the run: no new trial starts, running ones finish, and the exception propagates.
using DeliverFunction = std::function<void(const TrialSpec&, TrialOutcome&&)>;

/// Precondition: jobs >= 1. jobs == 1 runs every trial on the calling thread.
void run_trials(const std::vector<TrialSpec>& plan, int jobs, const TrialFunction& run, const DeliverFunction& deliver);

}  // namespace c2f::app::experiment
