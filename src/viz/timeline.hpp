#pragma once
// A picture of a trial's node states over time: a row per node path (in order of first
// transition), coloured by status (RUNNING orange, SUCCESS green, FAILURE red, SKIPPED grey,
// IDLE blank).
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "db/records.hpp"

namespace c2f::viz {

/// `end_time_s` closes the last interval of every row (at least the last transition's time).
/// `title` and `detail` are the two lines above the legend (viz/plot_trial.hpp's trial_title).
/// Pure: no I/O. An empty `transitions` gives a picture saying so.
cv::Mat render_timeline(const std::vector<db::TransitionRow>& transitions, double end_time_s, int width_px = 1200,
                        const std::string& title = "", const std::string& detail = "");

/// The status colours (BGR).
cv::Scalar status_colour(const std::string& status);

}  // namespace c2f::viz
