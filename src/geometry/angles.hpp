#pragma once
// Angle wrapping, including wrapping modulo an object's rotational symmetry.
#include <optional>

namespace c2f::geometry {

/// Wraps an angle in radians into (-pi, pi].
double wrap_angle(double angle_rad);

/// Wraps an angle in radians into (-period/2, period/2]. `period_rad` > 0.
double wrap_to_period(double angle_rad, double period_rad);

/// Rotational symmetry of an object seen from above: the smallest rotation (radians) that maps
/// it onto itself, or nullopt for round objects whose orientation is undefined.
/// A box has pi, a regular N-gon 2*pi/N, a cylinder or sphere none.
using SymmetryPeriod = std::optional<double>;

/// Signed smallest difference a - b modulo the symmetry period, in (-period/2, period/2];
/// nullopt when the symmetry is round.
std::optional<double> symmetric_angle_error(double a_rad, double b_rad, SymmetryPeriod period);

}  // namespace c2f::geometry
