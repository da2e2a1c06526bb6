// Pictures: trial plot (stage colours present), grid layout, timeline, image writing.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "example_db.hpp"
#include "viz/plot_trial.hpp"
#include "viz/timeline.hpp"

namespace c2f::viz {
namespace {

using db::Database;
using db::DbError;
using db::OpenMode;
using db::Sample;
using db::TransitionRow;
using db::TrialRow;
using db::testing::ScratchDir;

/// Pixels of `image` within ±`tolerance` of `colour` in every channel.
int count_colour(const cv::Mat& image, const cv::Scalar& colour, double tolerance = 0.0) {
  cv::Mat mask;
  const cv::Scalar delta(tolerance, tolerance, tolerance);
  cv::inRange(image, colour - delta, colour + delta, mask);
  return cv::countNonZero(mask);
}

/// Pixels whose channel `channel` (0 B, 1 G, 2 R) exceeds both others by more than 60: a
/// measure of "drawn in that colour" that includes anti-aliased edges.
int count_dominant(const cv::Mat& image, int channel) {
  int count = 0;
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) {
      const cv::Vec3b pixel = image.at<cv::Vec3b>(r, c);
      const int others = std::max(pixel[(channel + 1) % 3], pixel[(channel + 2) % 3]);
      if (pixel[channel] - others > 60) ++count;
    }
  }
  return count;
}

class Pictures : public ::testing::Test {
 protected:
  void SetUp() override {
    auto writer = Database::open(dir_.file("trials.db"), OpenMode::kReadWrite);
    run_id_ = db::testing::write_example_run(writer);
  }
  ScratchDir dir_;
  std::int64_t run_id_ = 0;
};

TEST_F(Pictures, TrialPlotHasEveryStageColour) {
  auto database = Database::open(dir_.file("trials.db"), OpenMode::kReadOnly);
  const TrialRow trial = list_trials(database).front();
  const cv::Mat image = render_trial(trial, trial_samples(database, trial.id), 400);
  EXPECT_EQ(image.size(), cv::Size(400, 400));
  // The same path outside the stages (stage 0, grey): only the legend has the stage colours.
  std::vector<Sample> unstaged = trial_samples(database, trial.id);
  for (Sample& sample : unstaged) sample.stage = 0;
  const cv::Mat legend_only = render_trial(trial, unstaged, 400);
  for (const auto& [stage, channel] : {std::pair{1, 2}, {2, 0}, {3, 1}}) {  // red, blue, green
    EXPECT_GT(count_dominant(image, channel), count_dominant(legend_only, channel) + 30) << "stage " << stage;
  }
  EXPECT_NO_THROW(render_trial(trial, {}, 120));
}

TEST_F(Pictures, GridTilesObjectsByPositions) {
  auto database = Database::open(dir_.file("trials.db"), OpenMode::kReadOnly);
  const int cell = 150;
  const cv::Mat grid = render_grid(database, run_id_, std::nullopt, cell);
  // Method defaults to multi: 2 objects × 3 positions (position_index 0, 1, 2).
  EXPECT_EQ(grid.rows, cell / 8 + cell / 8 + 2 * cell);  // title, column labels, two rows
  EXPECT_EQ(grid.cols, cell / 3 + 3 * cell);
  EXPECT_THROW(render_grid(database, run_id_, std::string("nonexistent"), cell), DbError);
  EXPECT_THROW(render_grid(database, 999, std::nullopt, cell), DbError);
}

TEST_F(Pictures, TimelineRowsAndColours) {
  const std::vector<TransitionRow> transitions{{0.0, 0, "Main", "Sequence", "IDLE", "RUNNING"},
                                               {0.0, 1, "Main/A", "A", "IDLE", "RUNNING"},
                                               {1.0, 1, "Main/A", "A", "RUNNING", "FAILURE"},
                                               {1.0, 0, "Main", "Sequence", "RUNNING", "FAILURE"}};
  const cv::Mat image = render_timeline(transitions, 2.0, 800);
  EXPECT_EQ(image.cols, 800);
  EXPECT_EQ(image.rows, 40 + 34 + 2 * 18 + 34);  // title, legend, two rows, time axis
  EXPECT_GT(count_colour(image, status_colour("RUNNING")), 500);
  EXPECT_GT(count_colour(image, status_colour("FAILURE")), 500);
  EXPECT_LT(count_colour(image, status_colour("SUCCESS")), 200);  // the legend swatch only
  EXPECT_NO_THROW(render_timeline({}, 0.0));
}

TEST_F(Pictures, WriteImage) {
  const cv::Mat image(10, 10, CV_8UC3, cv::Scalar(1, 2, 3));
  const std::string path = dir_.file("x.png");
  write_image(image, path);
  EXPECT_EQ(cv::imread(path).at<cv::Vec3b>(5, 5), cv::Vec3b(1, 2, 3));
  EXPECT_THROW(write_image(image, dir_.file("missing/dir/x.png")), DbError);
  EXPECT_THROW(write_image(image, dir_.file("x.unknown")), DbError);
}

}  // namespace
}  // namespace c2f::viz
