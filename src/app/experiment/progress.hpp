#pragma once
// A one-line progress counter with an ETA on stderr, redrawn in place ("\r"), only when stderr
// is a terminal; silent otherwise (pipes, CI logs, tests).
#include <chrono>
#include <cstdio>
#include <string>

namespace c2f::app::experiment {

class Progress {
 public:
  /// `total` trials to run now (after skipping resumed ones); `label` e.g. "fine".
  Progress(std::string label, int total, std::FILE* out = stderr);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// One more trial done; `failed` when it did not succeed.
  void advance(bool failed);
  /// Clears the line (called by the destructor too).
  void finish();

  bool enabled() const { return enabled_; }

 private:
  std::string label_;
  int total_ = 0, done_ = 0, failed_ = 0;
  std::FILE* out_;
  bool enabled_ = false;
  std::chrono::steady_clock::time_point start_;
};

/// "1m05s", "42s": a duration for the ETA. Precondition: seconds >= 0.
std::string format_duration(double seconds);

}  // namespace c2f::app::experiment
