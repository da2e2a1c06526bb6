#include "viz/timeline.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>
#include <string>

namespace c2f::viz {

using db::TransitionRow;

namespace {

const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kGrey(200, 200, 200);

struct Interval {
  double from_s, to_s;
  std::string status;
};

/// `text` shortened from the left to fit `width_px`.
std::string fit_label(const std::string& text, int width_px, double font_scale) {
  std::string label = text;
  int baseline = 0;
  while (label.size() > 4 &&
         cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, font_scale, 1, &baseline).width > width_px) {
    label = "..." + label.substr(std::min(label.size(), std::size_t{4}));
  }
  return label;
}

/// `text` cut at the end ("...") to fit `width_px`.
std::string fit_label_end(const std::string& text, int width_px, double font_scale) {
  int baseline = 0;
  std::string label = text;
  if (cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, font_scale, 1, &baseline).width <= width_px) return label;
  while (!label.empty() &&
         cv::getTextSize(label + "...", cv::FONT_HERSHEY_SIMPLEX, font_scale, 1, &baseline).width > width_px) {
    label.pop_back();
  }
  return label + "...";
}

}  // namespace

cv::Scalar status_colour(const std::string& status) {
  if (status == "RUNNING") return {0, 165, 255};
  if (status == "SUCCESS") return {0, 170, 0};
  if (status == "FAILURE") return {0, 0, 220};
  if (status == "SKIPPED") return {160, 160, 160};
  return kWhite;
}

cv::Mat render_timeline(const std::vector<TransitionRow>& transitions, double end_time_s, int width_px,
                        const std::string& title, const std::string& detail) {
  constexpr int kRowPx = 18, kTitlePx = 40, kHeaderPx = kTitlePx + 34, kAxisPx = 34;
  constexpr double kFont = 0.4;
  width_px = std::max(width_px, 400);
  std::vector<std::string> paths;
  std::map<std::string, std::vector<Interval>> rows;
  std::map<std::string, std::pair<double, std::string>> open;  // path → (since, status)
  double end_s = end_time_s;
  for (const TransitionRow& row : transitions) {
    if (!rows.contains(row.path)) {
      paths.push_back(row.path);
      rows[row.path];
    }
    if (const auto it = open.find(row.path); it != open.end()) {
      rows[row.path].push_back({it->second.first, row.time_s, it->second.second});
    }
    open[row.path] = {row.time_s, row.current};
    end_s = std::max(end_s, row.time_s);
  }
  for (const auto& [path, since] : open) rows[path].push_back({since.first, end_s, since.second});

  const int label_px = std::min(420, width_px / 3);
  const int plot_left = label_px + 8, plot_right = width_px - 16;
  const int height = kHeaderPx + std::max<int>(1, static_cast<int>(paths.size())) * kRowPx + kAxisPx;
  cv::Mat image(height, width_px, CV_8UC3, kWhite);
  const double start_s = transitions.empty() ? 0.0 : std::min(0.0, transitions.front().time_s);
  const double span_s = std::max(end_s - start_s, 1e-3);
  const auto to_x = [&](double t) {
    return plot_left + static_cast<int>(std::lround((t - start_s) / span_s * (plot_right - plot_left)));
  };

  cv::putText(image, fit_label_end(title, width_px - 12, 0.5), {6, 17}, cv::FONT_HERSHEY_SIMPLEX, 0.5, kBlack, 1,
              cv::LINE_AA);
  cv::putText(image, fit_label_end(detail, width_px - 12, kFont), {6, 34}, cv::FONT_HERSHEY_SIMPLEX, kFont,
              cv::Scalar(0, 0, 180), 1, cv::LINE_AA);
  int x = 8;
  for (const char* status : {"RUNNING", "SUCCESS", "FAILURE", "SKIPPED"}) {
    cv::rectangle(image, cv::Rect(x, kTitlePx + 10, 14, 12), status_colour(status), cv::FILLED);
    cv::putText(image, status, {x + 18, kTitlePx + 21}, cv::FONT_HERSHEY_SIMPLEX, kFont, kBlack, 1, cv::LINE_AA);
    x += 110;
  }
  cv::putText(image, "a row per node (path), coloured by its status over simulated time", {x, kTitlePx + 21},
              cv::FONT_HERSHEY_SIMPLEX, kFont, kBlack, 1, cv::LINE_AA);
  if (paths.empty()) {
    cv::putText(image, "no transitions recorded", {plot_left, kHeaderPx + 13}, cv::FONT_HERSHEY_SIMPLEX, kFont,
                cv::Scalar(0, 0, 200), 1, cv::LINE_AA);
  }
  for (std::size_t r = 0; r < paths.size(); ++r) {
    const int top = kHeaderPx + static_cast<int>(r) * kRowPx;
    if (r % 2 == 1) cv::rectangle(image, cv::Rect(0, top, width_px, kRowPx), cv::Scalar(246, 246, 246), cv::FILLED);
    cv::putText(image, fit_label(paths[r], label_px - 8, kFont), {6, top + 13}, cv::FONT_HERSHEY_SIMPLEX, kFont, kBlack,
                1, cv::LINE_AA);
  }
  // Time axis with ~10 ticks at a round step.
  const int axis_y = height - kAxisPx + 4;
  cv::line(image, {plot_left, axis_y}, {plot_right, axis_y}, kBlack, 1);
  const double raw_step = span_s / 10.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw_step)));
  double step = magnitude;
  for (const double factor : {1.0, 2.0, 5.0, 10.0}) {
    step = factor * magnitude;
    if (step >= raw_step) break;
  }
  for (double t = std::ceil(start_s / step) * step; t <= end_s + 1e-9; t += step) {
    const int tx = to_x(t);
    cv::line(image, {tx, axis_y}, {tx, axis_y + 4}, kBlack, 1);
    cv::line(image, {tx, kHeaderPx}, {tx, axis_y}, kGrey, 1);
    cv::putText(image, fmt::format("{:g}", t), {tx - 8, axis_y + 17}, cv::FONT_HERSHEY_SIMPLEX, kFont, kBlack, 1,
                cv::LINE_AA);
  }
  for (std::size_t r = 0; r < paths.size(); ++r) {
    const int top = kHeaderPx + static_cast<int>(r) * kRowPx;
    for (const Interval& interval : rows[paths[r]]) {
      if (interval.status == "IDLE") continue;
      const int x0 = to_x(interval.from_s);
      const int x1 = std::max(to_x(interval.to_s), x0 + 2);  // instantaneous states stay visible
      cv::rectangle(image, cv::Rect(x0, top + 3, x1 - x0, kRowPx - 6), status_colour(interval.status), cv::FILLED);
    }
  }
  cv::putText(image, "simulated time (s)", {6, axis_y + 17}, cv::FONT_HERSHEY_SIMPLEX, kFont, kBlack, 1, cv::LINE_AA);
  return image;
}

}  // namespace c2f::viz
