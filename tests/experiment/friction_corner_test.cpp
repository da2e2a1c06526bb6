// The friction corners of issue 19 (app/experiment/friction_corner.hpp): how a corner enters a
// scene, the --friction text, and the acceptance check.
#include "app/experiment/friction_corner.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace c2f::app::experiment {
namespace {

TEST(FrictionCorner, TheIssuesFourCorners) {
  const std::vector<FrictionCorner> expected{{0.065, 0.3}, {0.065, 1.0}, {0.6, 0.3}, {0.6, 1.0}};
  EXPECT_EQ(friction_corners(), expected);
}

TEST(FrictionCorner, SetsTableEveryCatalogueObjectAndTheSensor) {
  sim::Scene scene;
  scene.table.friction = 0.5;
  scene.tactile.friction = 0.3;
  scene.catalogue.objects.resize(3);
  scene.catalogue.objects[0].friction = 0.4;
  scene.catalogue.objects[2].friction = 0.6;
  set_friction_corner(scene, {0.065, 1.0});
  EXPECT_DOUBLE_EQ(scene.table.friction, 0.065);
  EXPECT_DOUBLE_EQ(scene.tactile.friction, 1.0);
  for (const sim::ObjectSpec& o : scene.catalogue.objects) EXPECT_DOUBLE_EQ(o.friction, 0.065);
}

TEST(FrictionCorner, ArgumentRoundTripsAndBadTextNamesTheOption) {
  EXPECT_EQ(friction_argument({0.065, 0.3}), "0.065,0.3");
  EXPECT_EQ(parse_friction_argument("0.065,0.3"), (FrictionCorner{0.065, 0.3}));
  EXPECT_EQ(parse_friction_argument(friction_argument({0.6, 1.0})), (FrictionCorner{0.6, 1.0}));
  for (const char* bad : {"0.065", "a,0.3", "0.1,", "0,0.3", "0.1,3", "0.1,0.3x", ""}) {
    try {
      parse_friction_argument(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("--friction"), std::string::npos) << e.what();
    }
  }
}

TEST(FrictionCorner, AcceptanceIsNinetyFivePercentThreeMillimetresTwoAndAHalfDegrees) {
  EXPECT_TRUE(meets_friction_acceptance(10, 10, 3.0, 2.9, 2.5));
  EXPECT_TRUE(meets_friction_acceptance(19, 20, 1, 1, std::nullopt));  // 95 %; round: no θ
  EXPECT_FALSE(meets_friction_acceptance(9, 10, 1, 1, 1));             // 90 %
  EXPECT_FALSE(meets_friction_acceptance(10, 10, 3.1, 1, 1));
  EXPECT_FALSE(meets_friction_acceptance(10, 10, 1, 3.1, 1));
  EXPECT_FALSE(meets_friction_acceptance(10, 10, 1, 1, 2.6));
  EXPECT_FALSE(meets_friction_acceptance(0, 0, 0, 0, 0));
}

}  // namespace
}  // namespace c2f::app::experiment
