#pragma once
// Runs the trials of a plan in `jobs` worker processes and hands each outcome to `deliver` in
// the calling process, in plan order (trial i is delivered only after trials 0..i-1), so the
// database sees the same sequence whatever `jobs` is.
//
// Why processes and not threads: the simulator reseeds ODE's process-wide random generator
// before each step (sim/world.cpp), so two worlds stepped on two threads of one process race on
// it and the results depend on the interleaving. Each worker is forked from the caller (Linux),
// runs whole trials one at a time on its own copy of that state, and sends each outcome back
// over a socket (outcome_wire.hpp); a trial then gives the same bytes in any worker as with
// jobs == 1. Only the calling process writes to the database.
#include <functional>
#include <string>
#include <vector>

#include "app/experiment/trial_runner.hpp"

namespace c2f::app::experiment {

/// Runs one trial: pure in its inputs. With jobs > 1 it runs in a forked worker process, so
/// side effects on the caller's memory are not seen by the caller.
using TrialFunction = std::function<TrialOutcome(const TrialSpec&)>;
/// The outcome of a trial whose worker process died (crashed, was killed): a fault trial with
/// `reason` (which names the signal or exit code). Runs in the calling process.
using LostTrialFunction = std::function<TrialOutcome(const TrialSpec&, const std::string& reason)>;
/// Receives trial outcomes in plan order in the calling process. An exception thrown here
/// stops the run: no new trial starts, the workers are killed, and the exception propagates.
using DeliverFunction = std::function<void(const TrialSpec&, TrialOutcome&&)>;

/// Precondition: jobs >= 1. jobs == 1 (or a plan of one trial) runs every trial in the calling
/// process, and then an exception from `run` propagates as it is. With jobs > 1 an exception
/// from `run` for trial i becomes a std::runtime_error with its message, thrown after trials
/// 0..i-1 are delivered (no trial after i is delivered); a worker that dies while running
/// trial i makes trial i `lost(...)` and a new worker takes its place.
void run_trials(const std::vector<TrialSpec>& plan, int jobs, const TrialFunction& run, const LostTrialFunction& lost,
                const DeliverFunction& deliver);

}  // namespace c2f::app::experiment
