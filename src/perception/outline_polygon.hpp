#pragma once
// The polygon of a blob's outline: how many flat faces the object shows from above, and the
// orientation frame the catalogue uses for it (sim/objects.xml: a regular prism has a flat face
// toward +x at theta = 0, a box its size_x side along x). Pure functions on pixel contours.
#include <opencv2/core.hpp>
#include <vector>

namespace c2f::perception {

/// Tolerance of the polygon fit, as a fraction of the outline's equivalent radius
/// sqrt(area / pi): above the few pixels by which blur and morphology round a corner at the
/// bottleneck, far below the 0.13 R by which a 12-gon's corner stands out of the chord of its
/// neighbours.
constexpr double kFaceFitTolerance = 0.04;
/// Fitted vertices closer than this fraction of the equivalent radius are one corner: the fit
/// may put two vertices on a corner rounded by blur (0.2 R apart on a box at 45°); a regular
/// 12-gon's sides are 0.53 R long, a 90 x 15 mm box's short side 0.72 R.
constexpr double kMinFaceLength = 0.3;
/// The fit tolerance never goes below this (px): the pixel staircase of a straight edge.
constexpr double kFaceFitMinTolerance_px = 1.0;
/// Polygons with more sides than this are reported as round.
constexpr int kMaxFaces = 12;
/// An outline whose nearest hull point is at least this fraction of its farthest one (from the
/// centroid) is round: a regular 12-gon has cos(15°) = 0.966, a circle 1 less pixel noise.
constexpr double kRoundRadialRatio = 0.975;
/// Fitted vertices turning the outline by less than this (deg) are not corners.
constexpr double kMinCornerTurn_deg = 12.0;

/// The number of flat faces (sides) of the convex hull of `contour` (pixel coordinates, any
/// order that cv::convexHull accepts): 3..kMaxFaces, or 0 for a round or unrecognised outline
/// (fewer than 3 points, a circle, or more than kMaxFaces sides). Round: the hull's nearest
/// point to the centroid is at least kRoundRadialRatio of its farthest. Otherwise
/// cv::approxPolyDP on the hull with a tolerance relative to the outline's size, then vertices
/// closer than kMinFaceLength are merged and near-straight ones dropped.
/// Reliable when the outline's equivalent radius is some 40 px or more (the bottleneck view);
/// smaller outlines may round off an octagon.
int count_faces(const std::vector<cv::Point>& contour);

/// The orientation in the catalogue's frame (rad, (-pi, pi]) of an object with `faces` flat
/// faces, from its bounding rectangle's direction `rectangle_direction_rad`
/// (rectangle_direction_rad(): the long side, turned so the centroid is on its +90° side).
/// A convex polygon's minimum-area rectangle is flush with one of its faces. For a regular
/// polygon whose side count is a multiple of 4 (box, octagon) both rectangle axes are face
/// normals, and the long side (a box's size_x) is kept. Otherwise (hexagon, pentagon, ...) the
/// long side runs across corners or along the flush face, and the face normal is the short side,
/// toward the centroid's side: the flush face, not the opposite vertex, for an odd count.
/// Round or unknown outlines (faces = 0) keep the rectangle's direction.
double face_normal_direction_rad(int faces, double rectangle_direction_rad);

}  // namespace c2f::perception
