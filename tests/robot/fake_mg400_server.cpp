// Runs the fake MG400 controller as a process on 127.0.0.1 for SECONDS seconds (default 10),
// printing its ports on the first line: "dashboard PORT motion PORT feedback PORT". At exit
// it prints every command it received to stderr ("received: PORT COMMAND"). Lets
// `c2f robot check` and `c2f run --backend mg400` be tried, and tested, without an arm.
//
//   fake_mg400_server [SECONDS] [--alarm-after-first-move-ms N]
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "fake_mg400.hpp"

namespace {
const char* port_name(c2f::robot::mg400::testing::Port p) {
  using c2f::robot::mg400::testing::Port;
  return p == Port::kDashboard ? "dashboard" : p == Port::kMotion ? "motion" : "feedback";
}
}  // namespace

int main(int argc, char** argv) {
  using namespace c2f::robot::mg400::testing;
  using Clock = std::chrono::steady_clock;
  double seconds = 10.0;
  long alarm_after_ms = -1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--alarm-after-first-move-ms") == 0 && i + 1 < argc) {
      alarm_after_ms = std::atol(argv[++i]);
    } else {
      seconds = std::atof(argv[i]);
    }
  }
  if (!(seconds > 0 && seconds < 3600)) {
    std::fprintf(stderr, "usage: fake_mg400_server [SECONDS in (0, 3600)] [--alarm-after-first-move-ms N]\n");
    return 2;
  }
  FakeMg400 fake;
  fmt::print("dashboard {} motion {} feedback {}\n", fake.dashboard_port(), fake.motion_port(), fake.feedback_port());
  std::fflush(stdout);
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  std::optional<Clock::time_point> first_move;
  bool alarmed = false;
  while (Clock::now() < end) {
    if (alarm_after_ms >= 0 && !alarmed) {
      if (!first_move) {
        for (const LoggedCommand& c : fake.log()) {
          if (c.port == Port::kMotion) first_move = c.received;
        }
      } else if (Clock::now() >= *first_move + std::chrono::milliseconds(alarm_after_ms)) {
        fake.raise_alarm();
        alarmed = true;
        fmt::print(stderr, "alarm raised\n");
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  for (const LoggedCommand& c : fake.log()) fmt::print(stderr, "received: {} {}\n", port_name(c.port), c.text);
  return 0;
}
