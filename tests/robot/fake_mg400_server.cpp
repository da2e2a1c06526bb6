// Runs the fake MG400 controller as a process on 127.0.0.1 for `seconds` seconds (default 10),
// printing its three ports on one line: "dashboard PORT motion PORT feedback PORT".
// Lets `c2f robot check --ip 127.0.0.1 --dashboard-port ...` be tried without an arm.
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "fake_mg400.hpp"

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 10.0;
  if (!(seconds > 0 && seconds < 3600)) {
    std::fprintf(stderr, "usage: fake_mg400_server [seconds in (0, 3600)]\n");
    return 2;
  }
  c2f::robot::mg400::testing::FakeMg400 fake;
  fmt::print("dashboard {} motion {} feedback {}\n", fake.dashboard_port(), fake.motion_port(), fake.feedback_port());
  std::fflush(stdout);
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  for (const auto& c : fake.log()) fmt::print(stderr, "received: {}\n", c.text);
  return 0;
}
