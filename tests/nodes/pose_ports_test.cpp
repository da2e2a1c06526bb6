#include <gtest/gtest.h>

#include "bt/string_converter.hpp"
#include "geometry/units.hpp"
#include "nodes/pose_ports.hpp"

namespace c2f::nodes {
namespace {

using bt::StringConverter;

TEST(PosePorts, Pose2ParsesMillimetresAndDegrees) {
  const geometry::Pose2 p = StringConverter<geometry::Pose2>::parse("380; -65 ;90");
  EXPECT_DOUBLE_EQ(p.x_m, 0.38);
  EXPECT_DOUBLE_EQ(p.y_m, -0.065);
  EXPECT_NEAR(p.theta_rad, geometry::kPi / 2, 1e-12);
  EXPECT_EQ(StringConverter<geometry::Pose2>::to_string(p), "380;-65;90");
}

TEST(PosePorts, Pose4RoundTrips) {
  const geometry::Pose4 p = StringConverter<geometry::Pose4>::parse("300;0;250;-45");
  EXPECT_DOUBLE_EQ(p.z_m, 0.25);
  EXPECT_EQ(StringConverter<geometry::Pose4>::to_string(p), "300;0;250;-45");
}

TEST(PosePorts, BadTextIsAConversionError) {
  EXPECT_THROW(StringConverter<geometry::Pose2>::parse("1;2"), bt::ConversionError);
  EXPECT_THROW(StringConverter<geometry::Pose2>::parse("1;x;2"), bt::ConversionError);
  EXPECT_THROW(StringConverter<geometry::Pose4>::parse("1;2;3"), bt::ConversionError);
  EXPECT_THROW(StringConverter<ObjectSize>::parse("50;-1;50"), bt::ConversionError);
  EXPECT_THROW(StringConverter<ObjectSize>::parse("50;50;50;2"), bt::ConversionError);
  EXPECT_THROW(StringConverter<ObjectSize>::parse("50;50;50;6.5"), bt::ConversionError);
}

TEST(PosePorts, ObjectSizeCarriesItsFaces) {
  // Three numbers: the paper's rectangle model; a fourth gives the number of faces.
  EXPECT_EQ(StringConverter<ObjectSize>::parse("60;52;50").faces, 4);
  const ObjectSize hexagon = StringConverter<ObjectSize>::parse("60;52;50;6");
  EXPECT_EQ(hexagon.faces, 6);
  EXPECT_NEAR(hexagon.width_m, 0.052, 1e-12);
  EXPECT_EQ(StringConverter<ObjectSize>::to_string(hexagon), "60;52;50;6");
  EXPECT_EQ(StringConverter<ObjectSize>::parse("70;70;60;0").faces, 0);
}

}  // namespace
}  // namespace c2f::nodes

TEST(PosePorts, SphereIsRoundAtItsCentreHeightOrConfirmed) {
  using c2f::nodes::is_sphere;
  using c2f::nodes::ObjectSize;
  EXPECT_TRUE(is_sphere(ObjectSize{0.076, 0.076, 0.076, 0}));   // CoarseReach's confirmed sphere
  EXPECT_TRUE(is_sphere(ObjectSize{0.078, 0.078, 0.040, 0}));   // a disc read at its centre's height
  EXPECT_FALSE(is_sphere(ObjectSize{0.066, 0.066, 0.058, 0}));  // the can: its top at 1.76 radii
  EXPECT_FALSE(is_sphere(ObjectSize{0.076, 0.076, 0.076, 4}));  // a cube
  EXPECT_FALSE(is_sphere(ObjectSize{0.078, 0.078, 0.020, 0}));  // a flat disc
}
