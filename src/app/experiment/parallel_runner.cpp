#include "app/experiment/parallel_runner.hpp"

#include <fmt/format.h>
#include <poll.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <optional>
#include <stdexcept>

#include "app/experiment/outcome_wire.hpp"
#include "app/experiment/worker_process.hpp"

namespace c2f::app::experiment {
namespace {

/// A place for one worker; the worker is started when there is a trial for it, and again
/// after it died.
struct Slot {
  std::optional<WorkerProcess> worker;
  std::optional<std::size_t> trial;  ///< the plan position it is running
};

/// Waits until at least one busy slot's socket has something (an answer, or end-of-file).
void wait_for_busy(std::vector<Slot>& slots) {
  std::vector<pollfd> fds;
  for (const Slot& s : slots) {
    if (s.trial) fds.push_back({s.worker->fd(), POLLIN, 0});
  }
  if (fds.empty()) throw std::logic_error("run_trials: waiting with no trial running");
  while (::poll(fds.data(), fds.size(), -1) < 0) {
    if (errno != EINTR)
      throw std::runtime_error(fmt::format("waiting for the worker processes: {}", std::strerror(errno)));
  }
}

}  // namespace

void run_trials(const std::vector<TrialSpec>& plan, int jobs, const TrialFunction& run, const LostTrialFunction& lost,
                const DeliverFunction& deliver) {
  if (jobs <= 1 || plan.size() <= 1) {
    for (const TrialSpec& spec : plan) deliver(spec, run(spec));
    return;
  }
  const WorkerProcess::Serve serve = [&](std::uint64_t i) { return encode_outcome(run(plan.at(i))); };
  std::vector<Slot> slots(std::min(static_cast<std::size_t>(jobs), plan.size()));
  std::vector<std::optional<TrialOutcome>> done(plan.size());
  std::vector<std::optional<std::string>> errors(plan.size());
  bool stopping = false;  // a trial threw: start no more
  std::size_t next_run = 0;

  // On every way out (a throw from deliver included) the slots' destructors kill the workers.
  for (std::size_t next_deliver = 0; next_deliver < plan.size();) {
    if (done[next_deliver]) {
      TrialOutcome outcome = std::move(*done[next_deliver]);
      done[next_deliver].reset();
      deliver(plan[next_deliver], std::move(outcome));
      ++next_deliver;
      continue;
    }
    if (errors[next_deliver]) throw std::runtime_error(*errors[next_deliver]);

    for (Slot& slot : slots) {
      if (stopping || next_run >= plan.size()) break;
      if (slot.trial) continue;
      if (slot.worker) {  // an idle worker may have been killed since its last answer
        WorkerMessage ignored;
        if (slot.worker->read_available(ignored) == WorkerProcess::Read::kClosed) {
          (void)slot.worker->reap();
          slot.worker.reset();
        }
      }
      if (!slot.worker) {
        std::vector<int> others;
        for (const Slot& s : slots) {
          if (s.worker) others.push_back(s.worker->fd());
        }
        slot.worker.emplace(WorkerProcess::start(serve, others));
      }
      slot.worker->send(next_run);
      slot.trial = next_run++;
    }

    wait_for_busy(slots);
    for (Slot& slot : slots) {
      if (!slot.trial) continue;
      const std::size_t i = *slot.trial;
      WorkerMessage message;
      switch (slot.worker->read_available(message)) {
        case WorkerProcess::Read::kPending: break;
        case WorkerProcess::Read::kMessage:
          if (message.ok) {
            done[i] = decode_outcome(message.payload);
          } else {
            errors[i] = std::move(message.payload);
            stopping = true;
          }
          slot.trial.reset();
          break;
        case WorkerProcess::Read::kClosed: {
          const pid_t pid = slot.worker->pid();
          const std::string how = slot.worker->reap();
          slot.worker.reset();
          slot.trial.reset();
          done[i] = lost(plan[i], fmt::format("worker process {} died while running the trial: {}", pid, how));
          break;
        }
      }
    }
  }
}

}  // namespace c2f::app::experiment
