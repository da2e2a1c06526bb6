#pragma once
// Keeps every transition of a run, in order, for `--json` and for tests.
#include <vector>

#include "bt/transition.hpp"

namespace c2f::app {

class TransitionRecorder final : public bt::TransitionObserver {
 public:
  void on_transition(const bt::Transition& t) override { transitions_.push_back(t); }
  const std::vector<bt::Transition>& transitions() const { return transitions_; }

 private:
  std::vector<bt::Transition> transitions_;
};

}  // namespace c2f::app
