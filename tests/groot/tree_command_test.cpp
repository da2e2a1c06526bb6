// `c2f tree TREE.xml -o tree.svg|png`: every node in the SVG, a PNG that decodes, bad input.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>

#include "cli_test_util.hpp"

namespace c2f::app::testing {
namespace {

const std::string kHello = std::string(C2F_SOURCE_DIR) + "/trees/examples/hello.xml";

TEST(TreeCommand, SvgHasEveryNodeWithItsNameAndPorts) {
  TempDir dir;
  const std::string svg = (dir.path() / "hello.svg").string();
  const CommandResult r = run_c2f({"tree", kHello, "-o", svg});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile(svg.c_str()), tinyxml2::XML_SUCCESS);
  std::vector<std::string> titles;
  for (const auto* g = doc.RootElement()->FirstChildElement("g"); g; g = g->NextSiblingElement("g")) {
    titles.push_back(g->FirstChildElement("text")->GetText());
    EXPECT_EQ(g->Attribute("data-status"), nullptr);
  }
  const std::vector<std::string> expected = {"Sequence \"hello\"",
                                             "Script \"init\"",
                                             "Repeat \"three_pushes\"",
                                             "Sequence",
                                             "Scripted \"push\"",
                                             "Script",
                                             "ScriptCondition \"counted\"",
                                             "Fallback \"place\"",
                                             "AlwaysFailure \"grasp\"",
                                             "SubTree Slide",
                                             "Sequence",
                                             "Scripted \"slide\"",
                                             "AlwaysSuccess \"never_skipped\"",
                                             "AlwaysFailure \"skipped\""};
  EXPECT_EQ(titles, expected);
  std::ifstream in(svg);
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* port : {"num_cycles: 3", "statuses: RUNNING;SUCCESS", "_skipIf: pushes == 3"}) {
    EXPECT_NE(all.find(port), std::string::npos) << port;
  }
}

TEST(TreeCommand, PngDecodes) {
  TempDir dir;
  const std::string png = (dir.path() / "hello.png").string();
  const CommandResult r = run_c2f({"tree", kHello, "-o", png});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cv::Mat image = cv::imread(png);
  ASSERT_FALSE(image.empty());
  EXPECT_GT(image.cols, 600);
  EXPECT_GT(image.rows, 200);
}

TEST(TreeCommand, BadInputExitsTwoWithAClearMessage) {
  TempDir dir;
  CommandResult r = run_c2f({"tree", kHello, "-o", (dir.path() / "hello.jpg").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("use .svg or .png"), std::string::npos) << r.err;
  const std::string broken = dir.write("broken.xml", "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><Nope/>");
  r = run_c2f({"tree", broken, "-o", (dir.path() / "b.svg").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("broken.xml"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "b.svg"));
}

}  // namespace
}  // namespace c2f::app::testing
