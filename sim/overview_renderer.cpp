#include "sim/overview_renderer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "sim/shape_mesh.hpp"

namespace c2f::sim {

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kInk(30, 30, 30);
const cv::Scalar kPaper(250, 250, 250);
const cv::Scalar kSensorColour(0, 200, 255);
const cv::Scalar kFlangeColour(0, 120, 255);
const cv::Scalar kWallColour(90, 95, 100);
constexpr double kGridStep_m = 0.05;
constexpr int kLegendRowPx = 20;

std::vector<Eigen::Vector2d> footprint(const ObjectSpec& spec) {
  if (spec.is_prism()) return spec.footprint_m;
  std::vector<Eigen::Vector2d> pts;
  for (int k = 0; k < 48; ++k) {
    const double a = 2 * 3.14159265358979323846 * k / 48;
    pts.emplace_back(spec.radius_m * std::cos(a), spec.radius_m * std::sin(a));
  }
  return pts;
}

cv::Scalar to_scalar(const Colour& c, double k = 1.0) { return {c.b * k, c.g * k, c.r * k}; }

/// `text` cut at the end ("...") to fit `width_px`.
std::string fit_text(const std::string& text, int width_px, double scale) {
  int baseline = 0;
  if (cv::getTextSize(text, kFont, scale, 1, &baseline).width <= width_px) return text;
  std::string cut = text;
  while (!cut.empty() && cv::getTextSize(cut + "...", kFont, scale, 1, &baseline).width > width_px) cut.pop_back();
  return cut + "...";
}

/// One legend entry: a swatch drawn by `kind` and its label.
struct LegendItem {
  enum Kind { kLine, kArrow, kOutline, kFilled, kCircle, kCross, kScaleBar } kind;
  cv::Scalar colour;
  std::string label;
};

std::vector<LegendItem> legend_items(const CellSnapshot& cell, const std::vector<Overlay>& overlays,
                                     const std::vector<PoseMarker>& markers) {
  std::vector<LegendItem> items;
  if (!cell.objects.empty()) items.push_back({LegendItem::kFilled, cv::Scalar(150, 150, 150), "object (named)"});
  if (!markers.empty()) items.push_back({LegendItem::kOutline, kTargetColour, "target"});
  if (!cell.walls.empty()) items.push_back({LegendItem::kFilled, kWallColour, "wall"});
  items.push_back({LegendItem::kCircle, kSensorColour, "sensor dome"});
  items.push_back({LegendItem::kCross, kFlangeColour, fmt::format("flange (z {:.0f} mm)", cell.flange.z_m * 1e3)});
  for (const Overlay& overlay : overlays) {
    if (overlay.label.empty()) continue;
    const bool seen =
        std::any_of(items.begin(), items.end(), [&](const LegendItem& i) { return i.label == overlay.label; });
    if (!seen)
      items.push_back({overlay.arrows ? LegendItem::kArrow : LegendItem::kLine, overlay.colour, overlay.label});
  }
  items.push_back({LegendItem::kScaleBar, kInk, "50 mm"});
  return items;
}

int item_width_px(const LegendItem& item, const OverviewStyle& style) {
  int baseline = 0;
  const int swatch = item.kind == LegendItem::kScaleBar ? static_cast<int>(std::lround(0.05 * style.px_per_m)) : 22;
  return swatch + 6 + cv::getTextSize(item.label, kFont, 0.4, 1, &baseline).width + 16;
}

/// Rows of legend items that fit `width_px`.
std::vector<std::vector<LegendItem>> legend_rows(const std::vector<LegendItem>& items, int width_px,
                                                 const OverviewStyle& style) {
  std::vector<std::vector<LegendItem>> rows(1);
  int used = 0;
  for (const LegendItem& item : items) {
    const int w = item_width_px(item, style);
    if (used + w > width_px && !rows.back().empty()) rows.emplace_back(), used = 0;
    rows.back().push_back(item);
    used += w;
  }
  return rows;
}

void draw_legend_item(cv::Mat& img, const LegendItem& item, cv::Point at, const OverviewStyle& style) {
  const int y = at.y - 4;
  int swatch = 22;
  switch (item.kind) {
    case LegendItem::kLine: cv::line(img, {at.x, y}, {at.x + swatch, y}, item.colour, 2, cv::LINE_AA); break;
    case LegendItem::kArrow:
      cv::arrowedLine(img, {at.x, y}, {at.x + swatch, y}, item.colour, 2, cv::LINE_AA, 0, 0.35);
      break;
    case LegendItem::kOutline: cv::rectangle(img, cv::Rect(at.x + 3, y - 6, 16, 12), item.colour, 2); break;
    case LegendItem::kFilled:
      cv::rectangle(img, cv::Rect(at.x + 3, y - 6, 16, 12), item.colour, cv::FILLED);
      cv::rectangle(img, cv::Rect(at.x + 3, y - 6, 16, 12), kInk, 1);
      break;
    case LegendItem::kCircle: cv::circle(img, {at.x + 11, y}, 6, item.colour, 2, cv::LINE_AA); break;
    case LegendItem::kCross: cv::drawMarker(img, {at.x + 11, y}, item.colour, cv::MARKER_TILTED_CROSS, 10, 2); break;
    case LegendItem::kScaleBar:
      swatch = static_cast<int>(std::lround(0.05 * style.px_per_m));
      cv::line(img, {at.x, y}, {at.x + swatch, y}, item.colour, 2);
      cv::line(img, {at.x, y - 5}, {at.x, y + 5}, item.colour, 2);
      cv::line(img, {at.x + swatch, y - 5}, {at.x + swatch, y + 5}, item.colour, 2);
      break;
  }
  cv::putText(img, item.label, {at.x + swatch + 6, at.y}, kFont, 0.4, kInk, 1, cv::LINE_AA);
}

/// Axes around the plot: ticks and labels every 50 mm, and the axes' names.
void draw_axes(cv::Mat& img, const TableSpec& t, const OverviewStyle& s, const cv::Rect& plot) {
  cv::rectangle(img, plot, kInk, 1);
  const double x0 = t.x_min_m - s.margin_m, x1 = t.x_max_m + s.margin_m;
  const double y0 = t.y_min_m - s.margin_m, y1 = t.y_max_m + s.margin_m;
  int baseline = 0;
  for (double x = std::ceil(x0 / kGridStep_m) * kGridStep_m; x <= x1 + 1e-9; x += kGridStep_m) {
    const int px = static_cast<int>(std::lround(overview_pixel(t, s, {x, y0}).x));
    const std::string label = fmt::format("{:.0f}", x * 1e3 + 0.0);
    const int w = cv::getTextSize(label, kFont, 0.4, 1, &baseline).width;
    cv::line(img, {px, plot.br().y}, {px, plot.br().y + 5}, kInk, 1);
    cv::putText(img, label, {px - w / 2, plot.br().y + 18}, kFont, 0.4, kInk, 1, cv::LINE_AA);
  }
  for (double y = std::ceil(y0 / kGridStep_m) * kGridStep_m; y <= y1 + 1e-9; y += kGridStep_m) {
    const int py = static_cast<int>(std::lround(overview_pixel(t, s, {x0, y}).y));
    const std::string label = fmt::format("{:.0f}", y * 1e3 + 0.0);
    const int w = cv::getTextSize(label, kFont, 0.4, 1, &baseline).width;
    cv::line(img, {plot.x - 5, py}, {plot.x, py}, kInk, 1);
    cv::putText(img, label, {plot.x - 8 - w, py + 5}, kFont, 0.4, kInk, 1, cv::LINE_AA);
  }
  const std::string x_name = "x (mm)";
  const int w = cv::getTextSize(x_name, kFont, 0.45, 1, &baseline).width;
  cv::putText(img, x_name, {plot.br().x - w, plot.br().y + 34}, kFont, 0.45, kInk, 1, cv::LINE_AA);
  // Inside the plot's top-left corner (the margin around the table), clear of the caption above.
  cv::putText(img, "y (mm)", {plot.x + 4, plot.y + 16}, kFont, 0.45, kPaper, 1, cv::LINE_AA);
}

}  // namespace

cv::Point2d overview_pixel(const TableSpec& t, const OverviewStyle& s, const Eigen::Vector2d& p) {
  return {s.axis_left_px + (p.x() - t.x_min_m + s.margin_m) * s.px_per_m,
          s.title_px + (t.y_max_m + s.margin_m - p.y()) * s.px_per_m};
}

cv::Mat render_overview(const CellSnapshot& cell, const std::vector<Overlay>& overlays,
                        const std::vector<PoseMarker>& markers, const OverviewCaption& caption,
                        const OverviewStyle& style) {
  const TableSpec& t = cell.table;
  const int plot_w = static_cast<int>(std::lround((t.x_max_m - t.x_min_m + 2 * style.margin_m) * style.px_per_m));
  const int plot_h = static_cast<int>(std::lround((t.y_max_m - t.y_min_m + 2 * style.margin_m) * style.px_per_m));
  const int w = style.axis_left_px + plot_w + 16;
  const auto rows = legend_rows(legend_items(cell, overlays, markers), w - 16, style);
  const int legend_h = static_cast<int>(rows.size()) * kLegendRowPx + 6;
  const int h = style.title_px + plot_h + style.axis_bottom_px + legend_h;
  cv::Mat img(h, w, CV_8UC3, kPaper);
  const cv::Rect plot(style.axis_left_px, style.title_px, plot_w, plot_h);
  img(plot).setTo(cv::Scalar(60, 60, 60));
  auto px = [&](const Eigen::Vector2d& p) { return overview_pixel(t, style, p); };
  auto ipx = [&](const Eigen::Vector2d& p) {
    const cv::Point2d q = px(p);
    return cv::Point(static_cast<int>(std::lround(q.x * 16)), static_cast<int>(std::lround(q.y * 16)));
  };
  cv::rectangle(img, px({t.x_min_m, t.y_max_m}), px({t.x_max_m, t.y_min_m}), to_scalar(t.colour), cv::FILLED);
  // A 50 mm grid helps judge distances.
  for (double x = std::ceil(t.x_min_m / kGridStep_m) * kGridStep_m; x <= t.x_max_m; x += kGridStep_m)
    cv::line(img, px({x, t.y_min_m}), px({x, t.y_max_m}), to_scalar(t.colour, 0.9), 1);
  for (double y = std::ceil(t.y_min_m / kGridStep_m) * kGridStep_m; y <= t.y_max_m; y += kGridStep_m)
    cv::line(img, px({t.x_min_m, y}), px({t.x_max_m, y}), to_scalar(t.colour, 0.9), 1);

  auto draw_solid = [&](const ObjectSpec& spec, const geometry::Pose2& pose, const cv::Scalar& fill, bool heading) {
    std::vector<cv::Point> poly;
    for (const auto& v : footprint(spec)) poly.push_back(ipx(geometry::transform(pose, v)));
    cv::fillConvexPoly(img, poly, fill, cv::LINE_AA, 4);
    cv::polylines(img, poly, true, cv::Scalar(20, 20, 20), 1, cv::LINE_AA, 4);
    if (heading) {
      const Eigen::Vector2d c = pose.position();
      const Eigen::Vector2d tip = geometry::transform(pose, {spec.bounding_radius_m() * 0.6, 0});
      cv::line(img, ipx(c), ipx(tip), cv::Scalar(255, 255, 255), 2, cv::LINE_AA, 4);
    }
  };
  for (const Wall& wall : cell.walls) draw_solid(wall_spec(wall), wall.pose, kWallColour, false);
  for (const PoseMarker& m : markers) {
    std::vector<cv::Point> poly;
    for (const auto& v : footprint(m.spec)) poly.push_back(ipx(geometry::transform(m.pose, v)));
    cv::polylines(img, poly, true, m.colour, 2, cv::LINE_AA, 4);
    cv::drawMarker(img, px(m.pose.position()), m.colour, cv::MARKER_CROSS, 10, 2);
    if (!m.label.empty())
      cv::putText(img, m.label, px(m.pose.position()) + cv::Point2d(6, -6), kFont, 0.4, m.colour, 1, cv::LINE_AA);
  }
  for (const ObjectState& o : cell.objects) {
    draw_solid(o.spec, o.planar(), to_scalar(o.spec.colour), o.spec.symmetry().has_value());
  }
  for (const Overlay& ov : overlays) {
    for (std::size_t i = 1; i < ov.points_m.size(); ++i) {
      if (ov.arrows)
        cv::arrowedLine(img, px(ov.points_m[i - 1]), px(ov.points_m[i]), ov.colour, ov.thickness_px, cv::LINE_AA, 0,
                        0.3);
      else
        cv::line(img, px(ov.points_m[i - 1]), px(ov.points_m[i]), ov.colour, ov.thickness_px, cv::LINE_AA);
    }
  }
  // Names last, over the paths, with a dark outline so they read on any colour.
  for (const ObjectState& o : cell.objects) {
    const cv::Point2d at = px(o.planar().position()) + cv::Point2d(-12, 4);
    cv::putText(img, o.name, at, kFont, 0.4, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(img, o.name, at, kFont, 0.4, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  // The sensor: dome outline at its centre, heading line, and the flange.
  const Eigen::Vector3d s = cell.X_TableSensor.translation();
  const Eigen::Vector3d x_S = cell.X_TableSensor.linear().col(0);
  const cv::Point2d c = px({s.x(), s.y()});
  const int r_px = static_cast<int>(std::lround(cell.dome_radius_m * style.px_per_m));
  cv::circle(img, c, r_px, kSensorColour, 2, cv::LINE_AA);
  cv::line(img, c, px({s.x() + x_S.x() * cell.dome_radius_m, s.y() + x_S.y() * cell.dome_radius_m}), kSensorColour, 2,
           cv::LINE_AA);
  cv::drawMarker(img, px({cell.flange.x_m, cell.flange.y_m}), kFlangeColour, cv::MARKER_TILTED_CROSS, 10, 2);

  // The frame: the plot's border may have been painted over by the table; redraw the bands.
  img(cv::Rect(0, 0, w, style.title_px)).setTo(kPaper);
  draw_axes(img, t, style, plot);
  cv::putText(img, fit_text(caption.title, w - 12, 0.5), {6, 19}, kFont, 0.5, kInk, 1, cv::LINE_AA);
  cv::putText(img, fit_text(caption.detail, w - 12, 0.42), {6, 40}, kFont, 0.42, kInk, 1, cv::LINE_AA);
  int y = style.title_px + plot_h + style.axis_bottom_px + kLegendRowPx - 4;
  for (const auto& row : rows) {
    int x = 8;
    for (const LegendItem& item : row) {
      draw_legend_item(img, item, {x, y}, style);
      x += item_width_px(item, style);
    }
    y += kLegendRowPx;
  }
  return img;
}

std::string video_path_problem(const std::string& path) {
  namespace fs = std::filesystem;
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (extension != ".mp4") return fmt::format("{}: a video must end in .mp4 (H.264, which browsers play)", path);
  const fs::path directory = fs::path(path).parent_path();
  std::error_code error;
  if (!directory.empty() && !fs::is_directory(directory, error)) {
    return fmt::format("{}: no such directory '{}'", path, directory.string());
  }
  return {};
}

VideoRecorder::VideoRecorder(std::string path, double fps) : path_(std::move(path)), fps_(fps) {
  if (const std::string problem = video_path_problem(path_); !problem.empty()) throw std::runtime_error(problem);
}

void VideoRecorder::open(cv::Size size) {
  size_ = cv::Size(size.width + size.width % 2, size.height + size.height % 2);
  // H.264 (libx264 through FFmpeg), 4:2:0: what browsers play.
  if (!writer_.open(path_, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps_, size_, true))
    throw std::runtime_error(
        fmt::format("{}: cannot open an H.264 video for writing (FFmpeg without libx264?)", path_));
}

void VideoRecorder::write(const cv::Mat& frame) {
  if (!writer_.isOpened()) open(frame.size());
  cv::Mat even;
  if (frame.size() == size_) {
    even = frame;
  } else if (frame.cols <= size_.width && frame.rows <= size_.height) {
    cv::copyMakeBorder(frame, even, 0, size_.height - frame.rows, 0, size_.width - frame.cols, cv::BORDER_REPLICATE);
  } else {
    cv::resize(frame, even, size_);
  }
  writer_.write(even);
  ++frames_;
}

void draw_caption(cv::Mat& image, const std::string& text) {
  const double scale = std::max(0.35, image.cols / 900.0);
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
  const int pad = 4;
  const cv::Rect band(0, std::max(0, image.rows - size.height - baseline - 2 * pad),
                      std::min(image.cols, size.width + 2 * pad),
                      std::min(image.rows, size.height + baseline + 2 * pad));
  image(band) *= 0.35;
  cv::putText(image, text, {pad, image.rows - baseline - pad}, cv::FONT_HERSHEY_SIMPLEX, scale,
              image.channels() == 1 ? cv::Scalar(255) : cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

}  // namespace c2f::sim
