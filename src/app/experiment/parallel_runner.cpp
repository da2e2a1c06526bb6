#include "app/experiment/parallel_runner.hpp"

#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

namespace c2f::app::experiment {

void run_trials(const std::vector<TrialSpec>& plan, int jobs, const TrialFunction& run, const DeliverFunction& deliver) {
  if (jobs <= 1 || plan.size() <= 1) {
    for (const TrialSpec& spec : plan) deliver(spec, run(spec));
    return;
  }
  std::mutex mutex;
  std::condition_variable ready;
  std::vector<std::optional<TrialOutcome>> done(plan.size());
  std::vector<std::exception_ptr> errors(plan.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};

  const auto worker = [&] {
    for (;;) {
      if (stop.load()) return;
      const std::size_t i = next.fetch_add(1);
      if (i >= plan.size()) return;
      std::optional<TrialOutcome> outcome;
      std::exception_ptr error;
      try {
        outcome = run(plan[i]);
      } catch (...) {
        error = std::current_exception();
      }
      {
        std::lock_guard lock(mutex);
        done[i] = std::move(outcome);
        errors[i] = error;
        if (error) stop = true;
      }
      ready.notify_all();
    }
  };
  std::vector<std::jthread> workers;
  const std::size_t n_workers = std::min(static_cast<std::size_t>(jobs), plan.size());
  for (std::size_t w = 0; w < n_workers; ++w) workers.emplace_back(worker);

  std::exception_ptr failure;
  for (std::size_t i = 0; i < plan.size() && !failure; ++i) {
    std::optional<TrialOutcome> outcome;
    {
      std::unique_lock lock(mutex);
      ready.wait(lock, [&] { return done[i].has_value() || errors[i] != nullptr; });
      if (errors[i]) {
        failure = errors[i];
        break;
      }
      outcome = std::move(done[i]);
      done[i].reset();
    }
    try {
      deliver(plan[i], std::move(*outcome));
    } catch (...) {
      failure = std::current_exception();
    }
  }
  stop = true;
  workers.clear();  // joins: running trials finish, none starts
  if (failure) std::rethrow_exception(failure);
}

}  // namespace c2f::app::experiment
