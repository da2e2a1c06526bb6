#include "app/experiment/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>

namespace c2f::app::experiment {

Progress::Progress(std::string label, int total, std::FILE* out)
    : label_(std::move(label)), total_(total), out_(out), enabled_(isatty(fileno(out)) != 0 && total > 0),
      start_(std::chrono::steady_clock::now()) {
  if (enabled_) fmt::print(out_, "\r{}: 0/{} trials", label_, total_), std::fflush(out_);
}

Progress::~Progress() { finish(); }

void Progress::advance(bool failed) {
  ++done_;
  if (failed) ++failed_;
  if (!enabled_) return;
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta_s = done_ > 0 ? elapsed_s / done_ * (total_ - done_) : 0.0;
  fmt::print(out_, "\r\033[K{}: {}/{} trials, {} not successful, {} elapsed, ETA {}", label_, done_, total_, failed_,
             format_duration(elapsed_s), format_duration(eta_s));
  std::fflush(out_);
}

void Progress::finish() {
  if (!enabled_) return;
  fmt::print(out_, "\r\033[K");
  std::fflush(out_);
  enabled_ = false;
}

std::string format_duration(double seconds) {
  const long s = std::lround(seconds);
  if (s < 60) return fmt::format("{}s", s);
  if (s < 3600) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
}

}  // namespace c2f::app::experiment
