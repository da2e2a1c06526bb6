#pragma once
// Unit conversions at the boundaries: SI inside the code, millimetres and degrees in XML,
// the command line and the database.
#include <numbers>

namespace c2f::geometry {

constexpr double kPi = std::numbers::pi;

constexpr double mm_to_m(double mm) { return mm * 1e-3; }
constexpr double m_to_mm(double m) { return m * 1e3; }
constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

}  // namespace c2f::geometry
