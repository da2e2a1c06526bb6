#include "control/footprint.hpp"

#include <cmath>

#include "geometry/angles.hpp"
#include "geometry/units.hpp"

namespace c2f::control {

using geometry::kPi;

namespace {
/// A regular polygon's apothem from its bounding rectangle's short side: an even polygon's short
/// side spans two flats (2a); an odd one's spans a flat and the opposite vertex (a + R, with
/// a = R cos(pi / n)).
double apothem_m(const Footprint& f) {
  if (f.faces % 2 == 0) return f.width_m / 2;
  const double c = std::cos(kPi / f.faces);
  return f.width_m * c / (1 + c);
}

bool along_length(double theta_rad, double normal_rad) {
  return std::abs(std::cos(normal_rad - theta_rad)) >= std::abs(std::sin(normal_rad - theta_rad));
}
}  // namespace

bool is_valid(const Footprint& f) { return f.length_m > 0 && f.width_m > 0 && (f.faces == 0 || f.faces >= 3); }

std::vector<double> face_normals_rad(const Footprint& f, double theta_rad) {
  std::vector<double> normals;
  for (int k = 0; k < f.faces; ++k) normals.push_back(geometry::wrap_angle(theta_rad + 2 * kPi * k / f.faces));
  return normals;
}

double centre_to_face_m(const Footprint& f, double theta_rad, double normal_rad) {
  if (f.faces == 0) return f.width_m / 2;
  if (f.faces == 4) return (along_length(theta_rad, normal_rad) ? f.length_m : f.width_m) / 2;
  return apothem_m(f);
}

double face_half_width_m(const Footprint& f, double theta_rad, double normal_rad) {
  if (f.faces == 0) return 0;
  if (f.faces == 4) return (along_length(theta_rad, normal_rad) ? f.width_m : f.length_m) / 2;
  return apothem_m(f) * std::tan(kPi / f.faces);
}

}  // namespace c2f::control
