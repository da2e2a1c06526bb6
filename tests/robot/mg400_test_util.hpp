#pragma once
// Shared set-up of the MG400 tests: a robot configured for a fake controller's ports.
#include <chrono>
#include <memory>

#include "fake_mg400.hpp"
#include "robot/mg400/mg400_robot.hpp"

namespace c2f::robot::mg400::testing {

/// Timing bound of the fault tests (the acceptance criterion, 200 ms), widened under the
/// sanitizers, which slow everything several times.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr std::chrono::milliseconds kFaultBound{1000};
#else
inline constexpr std::chrono::milliseconds kFaultBound{200};
#endif

inline Mg400Config fake_config(const FakeMg400& fake) {
  Mg400Config c;
  c.endpoint = {"127.0.0.1", fake.dashboard_port(), fake.motion_port(), fake.feedback_port()};
  c.timeouts.connect = std::chrono::milliseconds(1000);
  c.timeouts.reply = std::chrono::milliseconds(150);
  c.full_scale_linear_speed_m_s = 1.0;  // FakeMg400Options::full_scale_speed_mm_s = 1000
  c.move_timeout_margin = std::chrono::milliseconds(1000);
  return c;
}

}  // namespace c2f::robot::mg400::testing
