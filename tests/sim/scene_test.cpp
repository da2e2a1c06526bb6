#include <gtest/gtest.h>

#include <filesystem>

#include "sim/input_error.hpp"
#include "sim/scene.hpp"
#include "test_paths.hpp"

namespace c2f::sim {
namespace {

using test::source_path;
using test::write_temp;

TEST(Scene, PushSingleHasTheTableIIIProtocol) {
  Scene s = load_scene(source_path("sim/scenes/push_single.xml"));
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].type, "cuboid");
  EXPECT_EQ(s.initial_poses.size(), 3u);
  ASSERT_EQ(s.targets.size(), 1u);
  ASSERT_FALSE(s.blackboard.empty());
  EXPECT_EQ(s.blackboard[0].first, "target");
  EXPECT_EQ(s.blackboard[0].second, "380;0;0");
  set_object_type(s, 0, "hexagon");
  EXPECT_EQ(s.objects[0].type, "hexagon");
  EXPECT_THROW(set_object_type(s, 0, "teapot"), InputError);
  set_object_at_initial_pose(s, 0, "left");
  const auto placed = sample_objects(s, 3);
  EXPECT_DOUBLE_EQ(placed[0].pose.y_m, 0.070);
}

TEST(Scene, BoxPackingBoxFitsTheThreeObjectsSideBySide) {
  const Scene s = load_scene(source_path("sim/scenes/box_packing.xml"));
  ASSERT_EQ(s.objects.size(), 3u);
  // The back wall is the one wall of the box as long as the inner width plus two walls.
  double inner_y = 0;
  for (const Wall& w : s.walls)
    if (w.name == "box_px") inner_y = w.length_m - 2 * w.thickness_m;
  double widths = 0;
  for (const auto& o : s.objects) {
    const ObjectSpec& spec = *s.catalogue.find(o.type);
    double min_y = 1, max_y = -1;
    for (const auto& v : spec.footprint_m) {
      min_y = std::min(min_y, v.y());
      max_y = std::max(max_y, v.y());
    }
    widths += max_y - min_y;
  }
  EXPECT_GT(inner_y, widths + 0.02);
}

TEST(Scene, SamplingIsSeededAndStaysInRanges) {
  const Scene s = load_scene(source_path("sim/scenes/box_packing.xml"));
  const auto a = sample_objects(s, 7), b = sample_objects(s, 7), c = sample_objects(s, 8);
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].pose, b[i].pose);
    EXPECT_EQ(a[i].spec.mass_kg, b[i].spec.mass_kg);
    differs |= !(a[i].pose == c[i].pose);
    EXPECT_GE(a[i].pose.x_m, s.objects[i].x_m.lo);
    EXPECT_LE(a[i].pose.x_m, s.objects[i].x_m.hi);
  }
  EXPECT_TRUE(differs);
}

void expect_scene_error(const std::string& body, const std::string& line, const std::string& needle) {
  const std::string catalogue = source_path("sim/objects.xml");
  const std::string path =
      write_temp("bad_scene.xml", "<Scene>\n  <Catalogue path=\"" + catalogue + "\"/>\n" + body + "</Scene>\n");
  try {
    load_scene(path);
    FAIL() << "no error for " << body;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path + ":" + line), std::string::npos) << msg;
    EXPECT_NE(msg.find(needle), std::string::npos) << msg;
  }
}

TEST(Scene, ErrorsNameFileLineAndField) {
  expect_scene_error("  <Object type=\"teapot\" x_mm=\"1\" y_mm=\"2\"/>\n", "3", "unknown object 'teapot'");
  expect_scene_error("  <Object type=\"cuboid\" x_mm=\"300..200\" y_mm=\"2\"/>\n", "3", "x_mm");
  expect_scene_error("  <Object type=\"cuboid\" x_mm=\"300\" y_mm=\"0\"/>\n  <Camera fov_deg=\"abc\"/>\n", "4",
                     "fov_deg");
  expect_scene_error("  <Object type=\"cuboid\" x_mm=\"300\" y_mm=\"0\"/>\n  <Target name=\"t\" pose=\"1;2\"/>\n", "4",
                     "pose");
  expect_scene_error(
      "  <Object type=\"cuboid\" x_mm=\"300\" y_mm=\"0\"/>\n  <Blackboard>\n    <Entry key=\"k\"/>\n  </Blackboard>\n",
      "5", "value");
  expect_scene_error("  <Object type=\"cuboid\" x_mm=\"300\" y_mm=\"0\"/>\n  <Lamp/>\n", "4", "unknown element");
  expect_scene_error("  <Box pose=\"1;2;3\" inner_x_mm=\"10\" inner_y_mm=\"10\" opening=\"up\"/>\n", "3", "opening");
  expect_scene_error("", "1", "no <Object>");
}

/// load_scene's message for `path`.
std::string scene_error(const std::string& path) {
  try {
    load_scene(path);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << path << " loaded";
  return "";
}

// What tinyxml2 reports ("Error=XML_ERROR_... ErrorID=... Line number=...") is said in words.
TEST(Scene, MissingDirectoryAndMalformedFilesAreNamedAsSuch) {
  const std::string missing = write_temp("gone.xml", "") + ".absent";
  EXPECT_EQ(scene_error(missing), missing + ": No such file");
  const std::string directory = std::filesystem::path(write_temp("in_dir.xml", "")).parent_path().string();
  EXPECT_EQ(scene_error(directory), directory + ": is a directory, not an XML file");
  const std::string truncated = write_temp("cut.xml", "<Scene>\n  <Object type=\"cuboid\" x_mm=\"300\"");
  const std::string what = scene_error(truncated);
  EXPECT_EQ(what.rfind(truncated + ":2: malformed XML: ", 0), 0u) << what;
  EXPECT_EQ(what.find("ErrorID"), std::string::npos) << what;
  const std::string unquoted = write_temp("unquoted.xml", "<Scene>\n  <Object type=cuboid/>\n</Scene>\n");
  EXPECT_NE(scene_error(unquoted).find(":2: malformed XML: malformed attribute in <Object>"), std::string::npos)
      << scene_error(unquoted);
}

TEST(Scene, MissingCatalogueNamesTheSceneLine) {
  const std::string path =
      write_temp("nocat.xml", "<Scene>\n  <Catalogue path=\"/nonexistent/objects.xml\"/>\n</Scene>\n");
  try {
    load_scene(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":2"), std::string::npos) << e.what();
  }
}

TEST(Scene, ValidateFileChoosesByRootElement) {
  EXPECT_NE(validate_file(source_path("sim/objects.xml")).find("catalogue OK"), std::string::npos);
  EXPECT_NE(validate_file(source_path("sim/scenes/box_packing.xml")).find("scene 'box_packing' OK"), std::string::npos);
  EXPECT_THROW(validate_file(write_temp("other.xml", "<root/>")), InputError);
}

}  // namespace
}  // namespace c2f::sim
