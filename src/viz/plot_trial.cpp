#include "viz/plot_trial.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

namespace c2f::viz {

using db::Database;
using db::DbError;
using db::ObjectResult;
using db::PlanarPoseMm;
using db::Sample;
using db::TrialFilter;
using db::TrialResult;
using db::TrialRow;
using db::TrialStatus;

namespace {

using Outline = std::vector<std::pair<double, double>>;

const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kGridGrey(228, 228, 228);
const cv::Scalar kPathGrey(150, 150, 150);
const cv::Scalar kTargetColour(200, 0, 200);  // magenta, as sim/overview_renderer.hpp
const cv::Scalar kInitialGrey(90, 90, 90);

/// World (mm) → pixel mapping: the square [x_min, x_min + span] × [y_min, y_min + span] mm
/// onto the pixel square whose lower-left corner is (left_px, bottom_px).
struct View {
  double x_min_mm = 0.0, y_min_mm = 0.0, span_mm = 100.0, scale_px_per_mm = 1.0;
  int left_px = 0, bottom_px = 0;
  cv::Point to_pixel(double x_mm, double y_mm) const {
    return {static_cast<int>(std::lround(left_px + (x_mm - x_min_mm) * scale_px_per_mm)),
            static_cast<int>(std::lround(bottom_px - (y_mm - y_min_mm) * scale_px_per_mm))};
  }
};

/// Heights of the title band above the plot (title, detail, errors) and of the legend band
/// below it (two rows).
double font_scale_for(int size_px) { return std::max(0.3, size_px / 1200.0); }
int line_px(int size_px) { return std::max(10, static_cast<int>(30 * font_scale_for(size_px) * 1.6)); }
int header_px(int size_px) { return 3 * line_px(size_px) + 6 + line_px(size_px) / 2; }  // and "y (mm)"
int footer_px(int size_px) { return 2 * line_px(size_px) + 6; }

/// `text` cut at the end ("...") to fit `width_px`.
std::string fit_text(const std::string& text, int width_px, double scale) {
  int baseline = 0;
  if (cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline).width <= width_px) return text;
  std::string cut = text;
  while (!cut.empty() && cv::getTextSize(cut + "...", cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline).width > width_px) {
    cut.pop_back();
  }
  return cut + "...";
}

std::vector<std::pair<double, double>> outline_at(const Outline& outline, const PlanarPoseMm& pose) {
  const double theta = pose.theta_deg * std::numbers::pi / 180.0;
  const double c = std::cos(theta), s = std::sin(theta);
  std::vector<std::pair<double, double>> points;
  for (const auto& [x, y] : outline) points.emplace_back(pose.x_mm + c * x - s * y, pose.y_mm + s * x + c * y);
  return points;
}

void draw_object(cv::Mat& image, const View& view, const Outline& outline, const PlanarPoseMm& pose,
                 const cv::Scalar& colour, int thickness) {
  if (outline.size() < 3) {
    cv::circle(image, view.to_pixel(pose.x_mm, pose.y_mm), 6, colour, thickness, cv::LINE_AA);
    return;
  }
  std::vector<cv::Point> pixels;
  for (const auto& [x, y] : outline_at(outline, pose)) pixels.push_back(view.to_pixel(x, y));
  cv::polylines(image, pixels, true, colour, thickness, cv::LINE_AA);
}

void draw_cross(cv::Mat& image, cv::Point centre, const cv::Scalar& colour, int half_px) {
  cv::line(image, centre - cv::Point(half_px, 0), centre + cv::Point(half_px, 0), colour, 1, cv::LINE_AA);
  cv::line(image, centre - cv::Point(0, half_px), centre + cv::Point(0, half_px), colour, 1, cv::LINE_AA);
}

/// One object drawn on its own path: its outline, poses, and the samples whose object it is
/// (`index` nullopt: every sample, the single-object picture).
struct Track {
  std::string name;
  Outline outline;
  std::optional<PlanarPoseMm> initial, target, final_pose;
  std::optional<int> index;
  bool owns(const Sample& sample) const { return !index || sample.object_index == index; }
};

std::vector<Track> tracks_of(const TrialRow& trial, const std::vector<ObjectResult>& objects) {
  if (objects.empty()) {
    return {Track{trial.info.object, trial.info.outline_mm, trial.info.initial, trial.info.target,
                  trial.result.final_pose, std::nullopt}};
  }
  std::vector<Track> tracks;
  for (const ObjectResult& o : objects)
    tracks.push_back({o.name, o.outline_mm, o.initial, o.target, o.final_pose, o.index});
  return tracks;
}

View fit_view(const std::vector<Track>& tracks, const std::vector<Sample>& samples, int size_px) {
  double x_min = 1e300, x_max = -1e300, y_min = 1e300, y_max = -1e300;
  const auto extend = [&](double x, double y) {
    x_min = std::min(x_min, x), x_max = std::max(x_max, x), y_min = std::min(y_min, y), y_max = std::max(y_max, y);
  };
  const auto extend_pose = [&](const Outline& outline, const std::optional<PlanarPoseMm>& pose) {
    if (!pose) return;
    extend(pose->x_mm, pose->y_mm);
    for (const auto& [x, y] : outline_at(outline, *pose)) extend(x, y);
  };
  for (const Track& t : tracks) {
    extend_pose(t.outline, t.initial);
    extend_pose(t.outline, t.target);
    extend_pose(t.outline, t.final_pose);
  }
  for (const Sample& sample : samples) {
    extend(sample.ee_x_mm, sample.ee_y_mm);
    for (const Track& t : tracks) {
      if (t.owns(sample)) extend_pose(t.outline, sample.object);
    }
  }
  if (x_min > x_max) x_min = x_max = y_min = y_max = 0.0;
  const double span = std::max({x_max - x_min, y_max - y_min, 60.0}) * 1.1;
  const int margin_px = std::max(8, size_px / 40);
  const int side_px = size_px - header_px(size_px) - footer_px(size_px) - margin_px;
  View view;
  view.span_mm = span;
  view.scale_px_per_mm = side_px / span;
  view.left_px = (size_px - side_px) / 2;
  view.bottom_px = header_px(size_px) + side_px;
  view.x_min_mm = 0.5 * (x_min + x_max) - 0.5 * span;
  view.y_min_mm = 0.5 * (y_min + y_max) - 0.5 * span;
  return view;
}

/// The grid's step: the first of 10, 20, 50 ... mm that draws at most 8 lines across the view.
double grid_step_mm(const View& view) {
  double step_mm = 10.0;
  for (const double candidate : {10.0, 20.0, 50.0, 100.0, 200.0, 500.0}) {
    step_mm = candidate;
    if (view.span_mm / candidate <= 8.0) break;
  }
  return step_mm;
}

/// The grid, labelled in mm along the bottom (x) and the left (y), and the axes' names.
void draw_grid(cv::Mat& image, const View& view, double font_scale) {
  const double span_mm = view.span_mm;
  const double step_mm = grid_step_mm(view);
  const double x_end = view.x_min_mm + span_mm, y_end = view.y_min_mm + span_mm;
  for (double x = std::ceil(view.x_min_mm / step_mm) * step_mm; x <= x_end; x += step_mm) {
    cv::line(image, view.to_pixel(x, view.y_min_mm), view.to_pixel(x, y_end), kGridGrey, 1);
    cv::putText(image, fmt::format("{:.0f}", x + 0.0), view.to_pixel(x, view.y_min_mm) + cv::Point(2, -3),
                cv::FONT_HERSHEY_SIMPLEX, font_scale * 0.8, kPathGrey, 1, cv::LINE_AA);
  }
  for (double y = std::ceil(view.y_min_mm / step_mm) * step_mm; y <= y_end; y += step_mm) {
    cv::line(image, view.to_pixel(view.x_min_mm, y), view.to_pixel(x_end, y), kGridGrey, 1);
    cv::putText(image, fmt::format("{:.0f}", y + 0.0), view.to_pixel(view.x_min_mm, y) + cv::Point(2, -3),
                cv::FONT_HERSHEY_SIMPLEX, font_scale * 0.8, kPathGrey, 1, cv::LINE_AA);
  }
  const cv::Point top_left = view.to_pixel(view.x_min_mm, y_end), bottom_right = view.to_pixel(x_end, view.y_min_mm);
  cv::rectangle(image, top_left, bottom_right, kPathGrey, 1);
  int baseline = 0;
  const int x_name_px = cv::getTextSize("x (mm)", cv::FONT_HERSHEY_SIMPLEX, font_scale, 1, &baseline).width;
  // Outside the plot: "x (mm)" below its right end, "y (mm)" above its left end.
  cv::putText(image, "x (mm)", bottom_right + cv::Point(-x_name_px, static_cast<int>(36 * font_scale) + 2),
              cv::FONT_HERSHEY_SIMPLEX, font_scale, kBlack, 1, cv::LINE_AA);
  cv::putText(image, "y (mm)", top_left + cv::Point(0, -4), cv::FONT_HERSHEY_SIMPLEX, font_scale, kBlack, 1,
              cv::LINE_AA);
}

/// One legend entry: a swatch (an arrow, or an outline with `thickness`) and its label.
struct LegendEntry {
  cv::Scalar colour;
  std::string label;
  int thickness = 0;  ///< 0: an arrow; else an outline square of this thickness
};

void draw_legend(cv::Mat& image, const std::vector<LegendEntry>& entries, cv::Point at, double scale, int swatch_px) {
  int baseline = 0;
  for (const LegendEntry& entry : entries) {
    const int mid = at.y - swatch_px / 3;
    if (entry.thickness == 0) {
      cv::arrowedLine(image, {at.x, mid}, {at.x + swatch_px, mid}, entry.colour, 2, cv::LINE_AA, 0, 0.4);
    } else {
      cv::rectangle(image, cv::Rect(at.x + 2, mid - swatch_px / 3, swatch_px - 4, 2 * swatch_px / 3), entry.colour,
                    entry.thickness, cv::LINE_AA);
    }
    cv::putText(image, entry.label, {at.x + swatch_px + 4, at.y}, cv::FONT_HERSHEY_SIMPLEX, scale, kBlack, 1,
                cv::LINE_AA);
    at.x += swatch_px + 12 + cv::getTextSize(entry.label, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline).width;
  }
}

std::string error_text(const TrialResult& result) {
  std::string text;
  if (result.error_x_mm && result.error_y_mm) {
    text = fmt::format("err x {:.1f} y {:.1f} mm", *result.error_x_mm, *result.error_y_mm);
  }
  if (result.error_theta_deg) text += fmt::format(" theta {:.1f} deg", *result.error_theta_deg);
  return text;
}

}  // namespace

std::pair<std::string, std::string> trial_title(const TrialRow& trial) {
  const TrialStatus status = trial.result.status;
  std::string title = fmt::format("run {} trial {} (id {}): {}, {}: {}", trial.run_id, trial.info.trial_index, trial.id,
                                  trial.info.object, trial.info.method, to_string(status));
  std::string detail = status == TrialStatus::kSuccess ? std::string() : trial.result.reason;
  return {std::move(title), std::move(detail)};
}

cv::Scalar stage_colour(int stage) {
  switch (stage) {
    case 1: return {0, 0, 230};
    case 2: return {230, 60, 0};
    case 3: return {0, 170, 0};
    default: return kPathGrey;
  }
}

cv::Mat render_trial(const TrialRow& trial, const std::vector<Sample>& samples, int size_px,
                     const std::vector<ObjectResult>& objects) {
  size_px = std::max(size_px, 120);
  cv::Mat image(size_px, size_px, CV_8UC3, kWhite);
  const std::vector<Track> tracks = tracks_of(trial, objects);
  const View view = fit_view(tracks, samples, size_px);
  const double font_scale = font_scale_for(size_px);
  draw_grid(image, view, font_scale);

  for (const Track& t : tracks) {
    if (t.target) {
      draw_object(image, view, t.outline, *t.target, kTargetColour, 2);
      draw_cross(image, view.to_pixel(t.target->x_mm, t.target->y_mm), kTargetColour, 8);
    }
    // The object along its own path: an outline every ~40 px of centre travel, the centre's path.
    std::vector<cv::Point> centre_path;
    cv::Point last_outline(-10000, -10000);
    for (const Sample& sample : samples) {
      if (!sample.object || !t.owns(sample)) continue;
      const cv::Point centre = view.to_pixel(sample.object->x_mm, sample.object->y_mm);
      centre_path.push_back(centre);
      if (cv::norm(centre - last_outline) >= size_px / 15.0) {
        draw_object(image, view, t.outline, *sample.object, cv::Scalar(200, 200, 200), 1);
        last_outline = centre;
      }
    }
    if (centre_path.size() >= 2) cv::polylines(image, centre_path, false, kBlack, 1, cv::LINE_AA);
    if (t.initial) draw_object(image, view, t.outline, *t.initial, kInitialGrey, 1);
    if (t.final_pose) {
      draw_object(image, view, t.outline, *t.final_pose, kBlack, 2);
      draw_cross(image, view.to_pixel(t.final_pose->x_mm, t.final_pose->y_mm), kBlack, 4);
    }
  }
  // The sensor's path: arrows between samples at least ~2% of the picture apart.
  const double min_step_px = std::max(6.0, size_px / 50.0);
  const Sample* from = nullptr;
  for (const Sample& sample : samples) {
    if (from == nullptr) {
      from = &sample;
      continue;
    }
    const cv::Point a = view.to_pixel(from->ee_x_mm, from->ee_y_mm);
    const cv::Point b = view.to_pixel(sample.ee_x_mm, sample.ee_y_mm);
    if (cv::norm(b - a) < min_step_px && sample.stage == from->stage) continue;
    if (a != b) {
      const double tip = std::min(0.5, 8.0 / std::max(1.0, cv::norm(b - a)));
      cv::arrowedLine(image, a, b, stage_colour(sample.stage), std::max(1, size_px / 300), cv::LINE_AA, 0, tip);
    }
    from = &sample;
  }

  for (const Track& t : tracks) {
    if (!t.final_pose) continue;
    cv::putText(image, t.name, view.to_pixel(t.final_pose->x_mm, t.final_pose->y_mm) + cv::Point(6, 14),
                cv::FONT_HERSHEY_SIMPLEX, font_scale, kBlack, 1, cv::LINE_AA);
  }

  const int line_height_px = line_px(size_px);
  const auto [title, detail] = trial_title(trial);
  std::vector<std::string> lines{title, detail, error_text(trial.result)};
  if (detail.empty()) lines.erase(lines.begin() + 1);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    cv::putText(image, fit_text(lines[i], size_px - 12, font_scale * (i == 0 ? 1.1 : 1.0)),
                {6, static_cast<int>(i + 1) * line_height_px}, cv::FONT_HERSHEY_SIMPLEX,
                font_scale * (i == 0 ? 1.1 : 1.0), i == 1 && !detail.empty() ? cv::Scalar(0, 0, 180) : kBlack, 1,
                cv::LINE_AA);
  }
  if (samples.empty()) {
    cv::putText(image, "no trajectory samples", {view.left_px + 4, header_px(size_px) + line_height_px},
                cv::FONT_HERSHEY_SIMPLEX, font_scale, cv::Scalar(0, 0, 200), 1, cv::LINE_AA);
  }
  // Legend, two rows below the plot.
  const double legend_scale = std::max(0.3, font_scale * 0.9);
  const int swatch_px = std::max(10, size_px / 30);
  const int first_row_y = size_px - footer_px(size_px) + line_height_px - 2;
  draw_legend(image,
              {{stage_colour(1), "sensor, stage 1"},
               {stage_colour(2), "stage 2"},
               {stage_colour(3), "stage 3"},
               {kPathGrey, "other"}},
              {6, first_row_y}, legend_scale, swatch_px);
  draw_legend(image,
              {{kTargetColour, "target", 2},
               {kInitialGrey, "start", 1},
               {kBlack, "final", 2},
               {kGridGrey, fmt::format("grid {:.0f} mm", grid_step_mm(view)), 1}},
              {6, first_row_y + line_height_px}, legend_scale, swatch_px);
  return image;
}

cv::Mat render_grid(Database& database, std::int64_t run_id, std::optional<std::string> method, int cell_px) {
  TrialFilter filter;
  filter.run_id = run_id;
  std::vector<TrialRow> trials = list_trials(database, filter);
  if (!method) {
    const bool has_multi =
        std::any_of(trials.begin(), trials.end(), [](const TrialRow& t) { return t.info.method == "multi"; });
    if (has_multi) method = "multi";
  }
  if (method) {
    std::erase_if(trials, [&](const TrialRow& t) { return t.info.method != *method; });
  }
  if (trials.empty()) {
    throw DbError(fmt::format("{}: run {} has no trials{}", database.path(), run_id,
                              method ? fmt::format(" with method '{}'", *method) : std::string{}));
  }
  std::sort(trials.begin(), trials.end(),
            [](const TrialRow& a, const TrialRow& b) { return a.info.trial_index < b.info.trial_index; });
  // Rows: objects in order of appearance. Columns: (position, orientation) keys; trials
  // without a position index get one column per occurrence within their object.
  std::vector<std::string> objects;
  std::set<std::pair<int, int>> keys;
  std::map<std::pair<std::string, std::pair<int, int>>, const TrialRow*> cells;
  std::map<std::string, int> occurrences;
  for (const TrialRow& trial : trials) {
    if (std::find(objects.begin(), objects.end(), trial.info.object) == objects.end()) {
      objects.push_back(trial.info.object);
    }
    const int occurrence = occurrences[trial.info.object]++;
    const std::pair<int, int> key =
        trial.info.position_index ? std::pair{*trial.info.position_index, trial.info.orientation_index.value_or(0)}
                                  : std::pair{1000 + occurrence, 0};
    keys.insert(key);
    cells.try_emplace({trial.info.object, key}, &trial);
  }
  constexpr std::size_t kMaxColumns = 12;
  std::vector<std::pair<int, int>> columns(keys.begin(), keys.end());
  if (columns.size() > kMaxColumns) columns.resize(kMaxColumns);

  const int label_px = cell_px / 3;
  const int title_px = cell_px / 8;
  const int header_px = title_px + cell_px / 8;
  cv::Mat grid(header_px + static_cast<int>(objects.size()) * cell_px,
               label_px + static_cast<int>(columns.size()) * cell_px, CV_8UC3, kWhite);
  const double font_scale = cell_px / 600.0;
  const auto successes = std::count_if(trials.begin(), trials.end(),
                                       [](const TrialRow& t) { return t.result.status == TrialStatus::kSuccess; });
  const std::string title =
      fmt::format("run {}{}: {} trials, {} successful (rows: objects, columns: initial poses)", run_id,
                  method ? fmt::format(", method {}", *method) : "", trials.size(), successes);
  cv::putText(grid, fit_text(title, grid.cols - 12, font_scale * 1.2), {6, title_px - 8}, cv::FONT_HERSHEY_SIMPLEX,
              font_scale * 1.2, kBlack, 1, cv::LINE_AA);
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const auto [position, orientation] = columns[c];
    const std::string label = position >= 1000 ? fmt::format("trial {}", position - 1000 + 1)
                                               : fmt::format("position {} orient. {}", position + 1, orientation + 1);
    cv::putText(grid, label, {label_px + static_cast<int>(c) * cell_px + 6, header_px - 8}, cv::FONT_HERSHEY_SIMPLEX,
                font_scale, kBlack, 1, cv::LINE_AA);
  }
  for (std::size_t r = 0; r < objects.size(); ++r) {
    const int top = header_px + static_cast<int>(r) * cell_px;
    cv::putText(grid, objects[r], {6, top + cell_px / 2}, cv::FONT_HERSHEY_SIMPLEX, font_scale * 1.2, kBlack, 1,
                cv::LINE_AA);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const auto it = cells.find({objects[r], columns[c]});
      if (it == cells.end()) continue;
      const cv::Mat picture = render_trial(*it->second, trial_samples(database, it->second->id), cell_px);
      picture.copyTo(grid(cv::Rect(label_px + static_cast<int>(c) * cell_px, top, cell_px, cell_px)));
      cv::rectangle(grid, cv::Rect(label_px + static_cast<int>(c) * cell_px, top, cell_px, cell_px),
                    cv::Scalar(180, 180, 180), 1);
    }
  }
  return grid;
}

std::string image_path_problem(const std::string& path) {
  namespace fs = std::filesystem;
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension != ".png" && extension != ".jpg" && extension != ".jpeg") {
    return fmt::format("{}: a picture must end in .png, .jpg or .jpeg", path);
  }
  const fs::path directory = fs::path(path).parent_path();
  std::error_code error;
  if (!directory.empty() && !fs::is_directory(directory, error)) {
    return fmt::format("{}: no such directory '{}'", path, directory.string());
  }
  return {};
}

void write_image(const cv::Mat& image, const std::string& path) {
  if (const std::string problem = image_path_problem(path); !problem.empty()) throw DbError(problem);
  bool written = false;
  try {
    written = cv::imwrite(path, image);
  } catch (const cv::Exception& e) {
    throw DbError(fmt::format("{}: cannot write the picture: {}", path, e.what()));
  }
  if (!written) throw DbError(fmt::format("{}: cannot write the picture (bad extension or directory?)", path));
}

}  // namespace c2f::viz
