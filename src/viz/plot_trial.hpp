#pragma once
// Pictures of trials, as the paper's Tables IV and V: the object's outline along its path,
// its centre's path, the sensor's path as arrows coloured by stage (red stage 1, blue stage 2,
// green stage 3, grey outside the stages) and the target pose (magenta), seen from above (x
// right, y up, table frame, mm), as every c2f picture (docs/pictures.md).
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "db/database.hpp"
#include "db/queries.hpp"

namespace c2f::viz {

/// The picture's title, "run 1 trial 3 (id 4): hexagon, multi: failure", and, unless the trial
/// succeeded, its reason (which names the failing node: "PushStage2: ...").
std::pair<std::string, std::string> trial_title(const db::TrialRow& trial);

/// Draws one trial into a `size_px` square BGR image, with the title above, axes in mm and a
/// legend below. Pure: no I/O.
/// With `objects` (trial_objects rows of a multi-object trial) each object is drawn with its own
/// outline, target and poses along the path of the samples that name it (Sample::object_index).
cv::Mat render_trial(const db::TrialRow& trial, const std::vector<db::Sample>& samples, int size_px = 600,
                     const std::vector<db::ObjectResult>& objects = {});

/// Tiles trial pictures of run `run_id`: a row per object, a column per initial position
/// (position_index, orientation_index), the first trial of each cell (by trial_index).
/// `method` restricts the trials (default: "multi" if the run has any, else all). Throws
/// db::DbError if the run has no matching trials.
cv::Mat render_grid(db::Database& database, std::int64_t run_id, std::optional<std::string> method = std::nullopt,
                    int cell_px = 300);

/// Why `path` cannot take a picture, checked before any work: its extension is not .png, .jpg
/// or .jpeg, or its directory does not exist. Empty when it can.
std::string image_path_problem(const std::string& path);

/// Writes `image` to `path` (format from the extension). Throws db::DbError naming the path.
void write_image(const cv::Mat& image, const std::string& path);

/// The stage colours (BGR): 1 red, 2 blue, 3 green, else grey.
cv::Scalar stage_colour(int stage);

}  // namespace c2f::viz
