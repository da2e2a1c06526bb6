#pragma once
// `--verbose`: prints every transition as "[  0.040 s] Main/Sequence/Scripted#2  IDLE -> RUNNING".
#include <cstdio>

#include "bt/transition.hpp"

namespace c2f::bt {

class ConsoleLogger final : public TransitionObserver {
 public:
  /// `out` must outlive the logger (stdout / stderr by default stdout).
  explicit ConsoleLogger(std::FILE* out = stdout) : out_(out) {}
  void on_transition(const Transition& t) override;

 private:
  std::FILE* out_;
};

}  // namespace c2f::bt
