#include "control/object_centre.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/units.hpp"

using namespace c2f::control;
using c2f::geometry::kPi;

TEST(ObjectCentre, SquareContactIsHalfExtentBehindTheFace) {
  // Dome centre at the origin heading +x, R = 20 mm, 2 mm deep: face at x = 18 mm.
  const Eigen::Vector2d c = estimate_object_centre({0, 0, 0}, 0.02, 0.002, 0.0, 0.025, 0);
  EXPECT_NEAR(c.x(), 0.043, 1e-12);
  EXPECT_NEAR(c.y(), 0.0, 1e-12);
}

TEST(ObjectCentre, FollowsTheSensorHeading) {
  const Eigen::Vector2d c = estimate_object_centre({0.1, 0.2, kPi / 2}, 0.02, 0.0, 0.0, 0.03, 0);
  EXPECT_NEAR(c.x(), 0.1, 1e-12);
  EXPECT_NEAR(c.y(), 0.25, 1e-12);
}

TEST(ObjectCentre, TiltedFaceUsesItsNormal) {
  // A plane with inward normal at alpha; the tactile depth along x_S is (R - d) / cos(alpha)
  // where d is the plane's distance from the dome centre.
  const double R = 0.02, alpha = 0.3, plane_distance = 0.0185, half = 0.02;
  const double depth_along_x = (R - plane_distance) / std::cos(alpha);
  const Eigen::Vector2d contact = estimate_contact_point({0, 0, 0}, R, depth_along_x, alpha);
  EXPECT_NEAR(contact.norm(), plane_distance, 1e-12);
  EXPECT_NEAR(std::atan2(contact.y(), contact.x()), alpha, 1e-12);
  const Eigen::Vector2d c = estimate_object_centre({0, 0, 0}, R, depth_along_x, alpha, half, 0);
  EXPECT_NEAR(c.norm(), plane_distance + half, 1e-12);
}

TEST(ObjectCentre, ContactOffsetAlongTheFace) {
  // Sensor heading +x, touching 8 mm left of the face's centre: the centre is 8 mm to the right.
  const Eigen::Vector2d c = estimate_object_centre({0, 0, 0}, 0.02, 0.0, 0.0, 0.025, 0.008);
  EXPECT_NEAR(c.x(), 0.045, 1e-12);
  EXPECT_NEAR(c.y(), -0.008, 1e-12);
  // And back: the offset that explains a given centre.
  EXPECT_NEAR(contact_offset_for_centre({0, 0, 0}, 0.02, 0.0, 0.0, 0.025, c), 0.008, 1e-12);
  const c2f::geometry::Pose2 turned{0.3, 0.1, 1.0};
  const Eigen::Vector2d d = estimate_object_centre(turned, 0.02, 0.001, 0.1, 0.03, -0.004);
  EXPECT_NEAR(contact_offset_for_centre(turned, 0.02, 0.001, 0.1, 0.03, d), -0.004, 1e-12);
}

TEST(ObjectCentre, TurnSlidesTheFaceUnderTheDome) {
  // A 50 mm cube centred 45 mm ahead of a dome (R = 20 mm, face flat on it, contact 3 mm right of
  // the face's centre) turns 12 deg counter-clockwise about its centre; the dome stays put. The
  // reading after the turn: the face's normal at +12 deg from x_S and its distance from the dome
  // centre; with the offset the function gives, the centre estimate must stay on the centre.
  const double R = 0.02, half = 0.025, turn = c2f::geometry::deg_to_rad(12.0);
  const c2f::geometry::Pose2 X_TableSensor{0.1, 0.05, 0.0};
  const double offset_before = -0.003;
  const Eigen::Vector2d centre = estimate_object_centre(X_TableSensor, R, 0.0, 0.0, half, offset_before);
  // The dome centre relative to the object's centre, in the turned face frame (normal n', tangent t').
  const Eigen::Vector2d n{std::cos(turn), std::sin(turn)}, t{-std::sin(turn), std::cos(turn)};
  const Eigen::Vector2d dome = X_TableSensor.position() - centre;
  const double face_distance = -n.dot(dome) - half;  // from the dome centre to the face plane
  const double depth_along_x = (R - face_distance) / std::cos(turn);
  const double offset_after = contact_offset_after_turn_m(offset_before, half + R, turn);
  EXPECT_NEAR(offset_after, t.dot(dome), 1e-12);
  const Eigen::Vector2d c = estimate_object_centre(X_TableSensor, R, depth_along_x, turn, half, offset_after);
  EXPECT_NEAR(c.x(), centre.x(), 1e-9);
  EXPECT_NEAR(c.y(), centre.y(), 1e-9);
  // Without the turn's slide the estimate is off along the face by about (half + R) * turn.
  const Eigen::Vector2d stale = estimate_object_centre(X_TableSensor, R, depth_along_x, turn, half, offset_before);
  EXPECT_GT((stale - centre).norm(), 0.009);
}

TEST(ObjectCentre, CylinderCentreIsTheRadiusBehindTheContact) {
  // A 33 mm can touched 1 mm deep, straight ahead: 20 - 1 + 33 mm.
  EXPECT_NEAR(round_centre_distance_m(0.02, 0.02, 0.001, 0.0, {0.033, false}), 0.052, 1e-12);
  // A contact at 30 deg: the centre lies along the contact normal, whatever the sensor heading.
  const Eigen::Vector2d c = estimate_round_object_centre({0.1, 0.0, kPi / 2}, 0.02, 0.02, 0.0, kPi / 6, {0.03, false});
  EXPECT_NEAR((c - Eigen::Vector2d(0.1, 0.0)).norm(), 0.05, 1e-12);
  EXPECT_NEAR(std::atan2(c.y(), c.x() - 0.1), kPi / 2 + kPi / 6, 1e-12);
}

TEST(ObjectCentre, SphereTouchedBelowItsEquatorIsNearer) {
  // A 38 mm sphere resting on the table, the 20 mm dome's centre 20 mm up: touching without
  // indentation, the centres are 58 mm apart along a line rising 18 mm.
  const double touching = round_centre_distance_m(0.02, 0.02, 0.0, 0.0, {0.038, true});
  EXPECT_NEAR(touching, std::sqrt(0.058 * 0.058 - 0.018 * 0.018), 1e-12);
  EXPECT_LT(touching, 0.058 - 0.0025);
  // Pressed in by delta along the line of centres: the depth map sees delta / cos(phi) along x.
  const double cos_phi = std::sqrt(1 - (0.018 / 0.058) * (0.018 / 0.058)), delta = 0.0008;
  const double pressed = round_centre_distance_m(0.02, 0.02, delta / cos_phi, 0.0, {0.038, true});
  EXPECT_NEAR(pressed, std::sqrt((0.058 - delta) * (0.058 - delta) - 0.018 * 0.018), 1e-12);
  // At its equator's height the sphere is a cylinder to the dome.
  EXPECT_NEAR(round_centre_distance_m(0.02, 0.038, 0.001, 0.0, {0.038, true}),
              round_centre_distance_m(0.02, 0.038, 0.001, 0.0, {0.038, false}), 1e-12);
}

TEST(ObjectCentre, RoundCentreFollowsTheNormalNotAFaceOffset) {
  // The flat-face estimate with a 5 mm offset moves sideways; the round one stays on the normal.
  const Eigen::Vector2d flat = estimate_object_centre({0, 0, 0}, 0.02, 0.001, 0.1, 0.03, 0.005);
  const Eigen::Vector2d round = estimate_round_object_centre({0, 0, 0}, 0.02, 0.02, 0.001, 0.1, {0.03, false});
  EXPECT_NEAR(std::atan2(round.y(), round.x()), 0.1, 1e-12);
  EXPECT_GT((flat - round).norm(), 0.004);
}
