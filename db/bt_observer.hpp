#pragma once
// The adapter from the engine's transition observer to the trial logger (db → bt).
#include "bt/transition.hpp"
#include "db/trial_logger.hpp"

namespace c2f::db {

/// Forwards every node transition to `logger` (buffered into the open trial; dropped when no
/// trial is open). `logger` must outlive this observer.
class BtTransitionLogger final : public bt::TransitionObserver {
 public:
  explicit BtTransitionLogger(TrialLogger& logger) : logger_(logger) {}
  void on_transition(const bt::Transition& transition) override;

 private:
  TrialLogger& logger_;
};

/// The engine's transition as a database row.
TransitionRow to_row(const bt::Transition& transition);

}  // namespace c2f::db
