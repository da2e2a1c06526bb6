#pragma once
// An object's outline seen from above, as the skills know it from vision: its bounding
// rectangle and the number of flat faces it has. The pushing skills push square to a face, so
// every choice of push direction goes through the face normals defined here. Table frame, SI.
#include <vector>

namespace c2f::control {

/// The outline of an object whose pose is (x, y, theta):
/// - faces == 4: a rectangle, `length_m` along the object's x, `width_m` along its y; the face
///   normals are theta + k pi/2.
/// - faces >= 3, != 4: a regular polygon with a face normal along theta (the catalogue's "a flat
///   face toward +x"); `width_m` is its bounding rectangle's short side.
/// - faces == 0: round (cylinder, sphere): no faces, `width_m` is the diameter.
struct Footprint {
  double length_m = 0;
  double width_m = 0;
  int faces = 4;
};

/// The outward face normals (table frame, rad, wrapped) of `footprint` at orientation
/// `theta_rad`; empty for a round footprint.
std::vector<double> face_normals_rad(const Footprint& footprint, double theta_rad);

/// Distance from the centre to the face whose outward normal is `normal_rad` (for a rectangle
/// half the size across it; for a polygon its apothem; for a round footprint the radius).
/// Precondition: `normal_rad` is one of face_normals_rad (any direction when round).
double centre_to_face_m(const Footprint& footprint, double theta_rad, double normal_rad);

/// Half the width of that face along itself (for a round footprint: 0, a point contact).
double face_half_width_m(const Footprint& footprint, double theta_rad, double normal_rad);

/// Whether the footprint is valid: sizes > 0 and faces 0 or >= 3.
bool is_valid(const Footprint& footprint);

}  // namespace c2f::control
