// The in-order parallel runner: worker processes, plan-order delivery, stop on error, and
// workers that die.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

#include "app/experiment/parallel_runner.hpp"
#include "app/experiment/trial_plan.hpp"

namespace c2f::app::experiment {
namespace {

std::vector<TrialSpec> plan_of(int n) {
  std::vector<TrialSpec> plan;
  for (int i = 0; i < n; ++i) {
    TrialSpec spec;
    spec.index = i;
    spec.object = "o";
    spec.seed = trial_seed(5, "o", i);
    plan.push_back(spec);
  }
  return plan;
}

TrialOutcome lost_outcome(const TrialSpec& spec, const std::string& reason) {
  TrialOutcome out;
  out.info.trial_index = spec.index;
  out.result.status = db::TrialStatus::kFault;
  out.result.reason = reason;
  return out;
}

/// Counts the trials started in any process: each appends one byte to a file.
class StartLog {
 public:
  StartLog() : path_(std::filesystem::temp_directory_path() / ("c2f_runner_test_" + std::to_string(::getpid()))) {
    std::filesystem::remove(path_);
  }
  ~StartLog() { std::filesystem::remove(path_); }
  void started() const {
    const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0600);
    if (fd >= 0) {
      (void)::write(fd, "x", 1);
      ::close(fd);
    }
  }
  std::uintmax_t count() const { return std::filesystem::exists(path_) ? std::filesystem::file_size(path_) : 0; }

 private:
  std::filesystem::path path_;
};

TEST(ParallelRunner, DeliversInPlanOrderWithTheSameOutcomesForAnyJobs) {
  const std::vector<TrialSpec> plan = plan_of(17);
  const auto run = [](const TrialSpec& spec) {
    // Uneven durations, so later trials often finish first.
    std::this_thread::sleep_for(std::chrono::milliseconds((spec.index * 7) % 5));
    TrialOutcome out;
    out.info.trial_index = spec.index;
    out.result.error_x_mm = static_cast<double>(spec.seed % 1000) / 3.0;
    out.result.reason = std::to_string(::getpid());
    db::Sample sample;
    sample.time_s = 0.1 * spec.index;
    out.samples.assign(static_cast<std::size_t>(spec.index), sample);
    return out;
  };
  using Row = std::tuple<int, double, std::size_t, double>;
  std::vector<Row> serial, parallel;
  std::set<std::string> serial_pids, parallel_pids;
  run_trials(plan, 1, run, lost_outcome, [&](const TrialSpec& s, TrialOutcome&& o) {
    serial.emplace_back(s.index, *o.result.error_x_mm, o.samples.size(),
                        o.samples.empty() ? 0.0 : o.samples.back().time_s);
    serial_pids.insert(o.result.reason);
  });
  run_trials(plan, 4, run, lost_outcome, [&](const TrialSpec& s, TrialOutcome&& o) {
    EXPECT_EQ(o.info.trial_index, s.index);
    parallel.emplace_back(s.index, *o.result.error_x_mm, o.samples.size(),
                          o.samples.empty() ? 0.0 : o.samples.back().time_s);
    parallel_pids.insert(o.result.reason);
  });
  ASSERT_EQ(serial.size(), plan.size());
  for (std::size_t i = 0; i < serial.size(); ++i) EXPECT_EQ(std::get<0>(serial[i]), static_cast<int>(i));
  EXPECT_EQ(serial, parallel);
  // jobs 1 runs here; jobs 4 in up to four other processes.
  EXPECT_EQ(serial_pids, std::set<std::string>{std::to_string(::getpid())});
  EXPECT_FALSE(parallel_pids.contains(std::to_string(::getpid())));
  EXPECT_GE(parallel_pids.size(), 2u);
  EXPECT_LE(parallel_pids.size(), 4u);
}

TEST(ParallelRunner, AnErrorStopsTheRunAndPropagates) {
  const std::vector<TrialSpec> plan = plan_of(40);
  StartLog log;
  int delivered = 0;
  const auto run = [&](const TrialSpec& spec) {
    log.started();
    if (spec.index == 5) throw std::runtime_error("trial 5 broke");
    // Trials take a while, as real ones do, so the plan is not drained before trial 5 ends.
    std::this_thread::sleep_for(std::chrono::milliseconds(spec.index > 5 ? 20 : 2));
    return TrialOutcome{};
  };
  try {
    run_trials(plan, 3, run, lost_outcome, [&](const TrialSpec& s, TrialOutcome&&) {
      EXPECT_EQ(s.index, delivered);
      ++delivered;
    });
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "trial 5 broke");
  }
  EXPECT_EQ(delivered, 5);  // trials 0..4, in order
  EXPECT_GE(log.count(), 6u);
  EXPECT_LT(log.count(), 40u);

  delivered = 0;
  EXPECT_THROW(run_trials(
                   plan, 2, [](const TrialSpec&) { return TrialOutcome{}; }, lost_outcome,
                   [&](const TrialSpec& s, TrialOutcome&&) {
                     if (s.index == 3) throw std::runtime_error("database full");
                     ++delivered;
                   }),
               std::runtime_error);
  EXPECT_EQ(delivered, 3);
}

TEST(ParallelRunner, AWorkerThatDiesMakesItsTrialLostAndTheRunGoesOn) {
  const std::vector<TrialSpec> plan = plan_of(12);
  const auto run = [](const TrialSpec& spec) {
    if (spec.index == 3) ::raise(SIGKILL);
    if (spec.index == 6) std::abort();
    if (spec.index == 8) ::_exit(7);
    TrialOutcome out;
    out.info.trial_index = spec.index;
    out.result.reason = "ran";
    return out;
  };
  std::vector<std::string> reasons;
  run_trials(plan, 2, run, lost_outcome, [&](const TrialSpec& s, TrialOutcome&& o) {
    EXPECT_EQ(o.info.trial_index, s.index);
    EXPECT_EQ(o.result.status,
              s.index == 3 || s.index == 6 || s.index == 8 ? db::TrialStatus::kFault : db::TrialStatus::kSuccess);
    reasons.push_back(o.result.reason);
  });
  ASSERT_EQ(reasons.size(), plan.size());
  EXPECT_NE(reasons[3].find("died while running the trial: killed by signal 9"), std::string::npos) << reasons[3];
  EXPECT_NE(reasons[6].find("killed by signal 6"), std::string::npos) << reasons[6];
  EXPECT_NE(reasons[8].find("exited with status 7"), std::string::npos) << reasons[8];
  for (int i : {0, 1, 2, 4, 5, 7, 9, 10, 11}) EXPECT_EQ(reasons[static_cast<std::size_t>(i)], "ran") << i;
}

TEST(ParallelRunner, OneJobRunsHereAndLetsExceptionsThrough) {
  const std::vector<TrialSpec> plan = plan_of(3);
  struct Custom {};
  int delivered = 0;
  EXPECT_THROW(run_trials(
                   plan, 1,
                   [](const TrialSpec& spec) {
                     if (spec.index == 1) throw Custom{};
                     return TrialOutcome{};
                   },
                   lost_outcome, [&](const TrialSpec&, TrialOutcome&&) { ++delivered; }),
               Custom);
  EXPECT_EQ(delivered, 1);
}

}  // namespace
}  // namespace c2f::app::experiment
