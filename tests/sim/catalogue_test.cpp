#include <gtest/gtest.h>

#include "sim/catalogue.hpp"
#include "sim/input_error.hpp"
#include "test_paths.hpp"

namespace c2f::sim {
namespace {

using test::source_path;
using test::write_temp;

TEST(Catalogue, LoadsThePapersObjects) {
  const Catalogue c = load_catalogue(source_path("sim/objects.xml"));
  for (const char* name : {"cuboid", "hexagon", "octagon", "glass_jar", "apple", "can"}) {
    const ObjectSpec* o = c.find(name);
    ASSERT_NE(o, nullptr) << name;
    EXPECT_GE(2 * o->bounding_radius_m(), 0.040) << name;
    EXPECT_LE(2 * o->bounding_radius_m(), 0.100) << name;
    EXPECT_GE(o->mass_kg, 0.1) << name;
    EXPECT_LE(o->mass_kg, 0.6) << name;
  }
  EXPECT_EQ(c.find("hexagon")->footprint_m.size(), 6u);
  EXPECT_EQ(c.find("octagon")->footprint_m.size(), 8u);
  EXPECT_FALSE(c.find("apple")->symmetry().has_value());
  EXPECT_NEAR(*c.find("hexagon")->symmetry(), 3.14159265358979 / 3, 1e-12);
}

TEST(Catalogue, PolygonPrismIsRecentredAndCounterClockwise) {
  const std::string path = write_temp(
      "poly.xml",
      "<Objects>\n"
      "  <Object name=\"t\" shape=\"polygon_prism\" vertices_mm=\"0,0;0,60;60,0\" height_mm=\"40\" mass_kg=\"0.2\"/>\n"
      "</Objects>\n");
  const Catalogue c = load_catalogue(path);
  const auto& fp = c.objects[0].footprint_m;
  ASSERT_EQ(fp.size(), 3u);
  const Eigen::Vector2d centroid = (fp[0] + fp[1] + fp[2]) / 3;
  EXPECT_NEAR(centroid.norm(), 0, 1e-12);
  const double cross = (fp[1] - fp[0]).x() * (fp[2] - fp[1]).y() - (fp[1] - fp[0]).y() * (fp[2] - fp[1]).x();
  EXPECT_GT(cross, 0);
}

void expect_error(const std::string& text, const std::string& needle1, const std::string& needle2) {
  const std::string path = write_temp("bad_catalogue.xml", text);
  try {
    load_catalogue(path);
    FAIL() << "no error for " << text;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path + ":" + needle1), std::string::npos) << msg;
    EXPECT_NE(msg.find(needle2), std::string::npos) << msg;
  }
}

TEST(Catalogue, ErrorsNameFileLineAndField) {
  expect_error(
      "<Objects>\n\n  <Object name=\"a\" shape=\"box\" size_x_mm=\"abc\" size_y_mm=\"5\" height_mm=\"5\" "
      "mass_kg=\"1\"/>\n</Objects>",
      "3", "size_x_mm");
  expect_error("<Objects>\n  <Object name=\"a\" shape=\"blob\" mass_kg=\"1\"/>\n</Objects>", "2",
               "unknown shape 'blob'");
  expect_error("<Objects>\n  <Object name=\"a\" shape=\"sphere\" radius_mm=\"20\"/>\n</Objects>", "2", "mass_kg");
  expect_error(
      "<Objects>\n  <Object name=\"a\" shape=\"sphere\" radius_mm=\"20\" mass_kg=\"1\" colour=\"red\"/>\n</Objects>",
      "2", "colour");
  expect_error(
      "<Objects>\n  <Object name=\"a\" shape=\"sphere\" radius_mm=\"20\" mass_kg=\"1\" raduis_mm=\"3\"/>\n</Objects>",
      "2", "raduis_mm");
  expect_error(
      "<Objects>\n  <Object name=\"a\" shape=\"polygon_prism\" vertices_mm=\"0,0;10,0;10,10;5,2\" height_mm=\"5\" "
      "mass_kg=\"1\"/>\n</Objects>",
      "2", "not strictly convex");
  expect_error(
      "<Objects>\n  <Object name=\"a\" shape=\"sphere\" radius_mm=\"20\" mass_kg=\"1\"/>\n  <Object name=\"a\" "
      "shape=\"sphere\" radius_mm=\"20\" mass_kg=\"1\"/>\n</Objects>",
      "3", "duplicate object 'a'");
  expect_error("<Objects>\n  <Object name=\"a\" shape=\"sphere\" radius_mm=\"20\" mass_kg=\"1\">\n</Objects>", "",
               "malformed XML");
  expect_error("<Things/>", "1", "<Objects>");
  expect_error(
      "<Objects>\n  <Object name=\"a\" shape=\"sphere\" radius_mm=\"20\" mass_kg=\"1\" material=\"wood\"/>\n</Objects>",
      "2", "'material': expected 'opaque' or 'glass', got 'wood'");
}

TEST(Catalogue, TheGlassJarIsGlass) {
  const Catalogue c = load_catalogue(source_path("sim/objects.xml"));
  EXPECT_TRUE(c.find("glass_jar")->glass);
  EXPECT_FALSE(c.find("can")->glass);
}

}  // namespace
}  // namespace c2f::sim
