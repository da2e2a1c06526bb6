// The rough edges a newcomer hit (issue 18): a failed command writes nothing, --seed -1 is
// refused, library messages are said in words, output paths are checked before the run, and the
// picture and video of a sim run carry their title, targets and legend.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "cli_test_util.hpp"

namespace c2f::app::testing {
namespace {

namespace fs = std::filesystem;

const std::string kScene = std::string(C2F_SOURCE_DIR) + "/sim/scenes/push_single.xml";
const std::string kTree = std::string(C2F_SOURCE_DIR) + "/trees/push_to_pose.xml";

TEST(RoughEdges, AFailedRunCreatesNoDatabase) {
  TempDir dir;
  const std::string db = (dir.path() / "x.db").string();
  const std::string truncated =
      dir.write("cut.xml", "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"Main\">\n    <Sequence>\n");
  const std::string typed =
      dir.write("typed.xml", main_tree("    <Repeat num_cycles=\"{n}\">\n      <AlwaysSuccess/>\n    </Repeat>"));
  const std::string missing = (dir.path() / "absent.xml").string();
  const struct {
    std::vector<std::string> args;
    std::string message;
  } cases[] = {
      {{missing}, missing + ": No such file"},
      {{dir.path().string()}, dir.path().string() + ": is a directory"},
      {{truncated}, truncated + ":3: malformed XML: "},
      {{typed, "--set", "n=many"}, "--set n=many"},
      {{typed, "--set", "novalue"}, "KEY=VALUE"},
      {{typed, "--scene", dir.path().string()}, dir.path().string() + ": is a directory, not an XML file"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args{"run"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    args.insert(args.end(), {"--backend", "sim", "--db", db});
    if (std::find(args.begin(), args.end(), "--scene") == args.end()) args.insert(args.end(), {"--scene", kScene});
    const CommandResult r = run_c2f(args);
    EXPECT_EQ(r.exit_code, 2) << c.args[0] << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("ErrorID"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(db)) << c.args[0] << " created " << db;
  }
}

TEST(RoughEdges, NegativeSeedIsRefusedByEveryCommand) {
  TempDir dir;
  const std::string tree = dir.write("t.xml", main_tree("    <AlwaysSuccess/>"));
  const std::string db = (dir.path() / "x.db").string();
  const std::vector<std::vector<std::string>> commands{{"run", tree, "--backend", "sim", "--scene", kScene, "--db", db},
                                                       {"demo", "--db", db},
                                                       {"experiment", "fine", "--db", db},
                                                       {"scene", kScene},
                                                       {"collect", "coarse", "--out",
                                                        (dir.path() / "d.yml.gz").string()},
                                                       {"train", "coarse", "--out-dir", dir.path().string()},
                                                       {"eval", "coarse"}};
  for (std::vector<std::string> args : commands) {
    args.insert(args.end(), {"--seed", "-1"});
    const CommandResult r = run_c2f(args);
    EXPECT_EQ(r.exit_code, 2) << args[0] << ": " << r.out << r.err;
    EXPECT_NE(r.err.find("a seed is a whole number from 0 to 18446744073709551615, got '-1'"), std::string::npos)
        << args[0] << ": " << r.err;
    EXPECT_EQ(r.out.find("18446744073709551615"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(db));
  }
}

TEST(RoughEdges, OutputPathsAreCheckedBeforeTheRun) {
  TempDir dir;
  const std::string db = (dir.path() / "x.db").string();
  const std::string svg = (dir.path() / "out.svg").string(), gif = (dir.path() / "out.gif").string();
  const struct {
    std::vector<std::string> args;
    std::string message;
  } cases[] = {
      {{"run", kTree, "--backend", "sim", "--scene", kScene, "--db", db, "--plot", svg},
       "must end in .png, .jpg or .jpeg"},
      {{"run", kTree, "--backend", "sim", "--scene", kScene, "--db", db, "--video", gif}, "must end in .mp4"},
      {{"demo", "--db", db, "--plot", svg}, "must end in .png, .jpg or .jpeg"},
      {{"demo", "--db", db, "--video", (dir.path() / "no" / "v.mp4").string()}, "no such directory"},
      {{"scene", kScene, "--overview", (dir.path() / "noext").string()}, "must end in .png, .jpg or .jpeg"},
  };
  for (const auto& c : cases) {
    const CommandResult r = run_c2f(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args[0] << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("OpenCV"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "") << "ran before checking: " << r.out;
    EXPECT_FALSE(fs::exists(db));
  }
}

/// The bytes of `path`.
std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A short run (0.5 s simulated, stopped by --max-ticks): the picture has its title band, the
// target in magenta and a legend; the video is H.264 in MP4, which browsers play.
TEST(RoughEdges, PictureAndVideoOfASimRun) {
  TempDir dir;
  const fs::path png = dir.path() / "p.png", mp4 = dir.path() / "v.mp4";
  const CommandResult r = run_c2f({"run", kTree, "--backend", "sim", "--scene", kScene, "--no-db", "--max-ticks", "25",
                                   "--plot", png.string(), "--video", mp4.string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;  // still running at the tick limit: a failure
  const cv::Mat picture = cv::imread(png.string());
  ASSERT_FALSE(picture.empty()) << r.out << r.err;
  cv::Mat magenta;
  cv::inRange(picture, cv::Scalar(190, 0, 190), cv::Scalar(210, 10, 210), magenta);
  EXPECT_GT(cv::countNonZero(magenta), 100) << "the target outline";
  // Title band (top 48 rows): dark text on light paper.
  cv::Mat title_ink;
  cv::inRange(picture.rowRange(0, 48), cv::Scalar(0, 0, 0), cv::Scalar(80, 80, 80), title_ink);
  EXPECT_GT(cv::countNonZero(title_ink), 200);
  const std::string video = bytes_of(mp4);
  ASSERT_GT(video.size(), 1000u);
  EXPECT_EQ(video.substr(4, 4), "ftyp");
  EXPECT_NE(video.find("avc1"), std::string::npos) << "H.264";
  EXPECT_NE(video.find("x264"), std::string::npos) << "encoded by libx264";
}

}  // namespace
}  // namespace c2f::app::testing
