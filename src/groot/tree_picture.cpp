#include "groot/tree_picture.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <opencv2/imgproc.hpp>

#include "bt/control_node.hpp"
#include "bt/decorator_node.hpp"
#include "bt/decorators/subtree_node.hpp"
#include "bt/script/program.hpp"

namespace c2f::groot {
namespace {

constexpr double kLegendHeightPx = 36.0;

struct LegendItem {
  std::string label;
  std::string colour;
};

std::vector<LegendItem> legend(bool by_status) {
  if (by_status) {
    return {{"not ticked (IDLE)", "#eeeeee"},
            {"RUNNING (halted)", "#ffc107"},
            {"SUCCESS", "#66bb6a"},
            {"FAILURE", "#ef5350"},
            {"SKIPPED", "#b0bec5"}};
  }
  return {{"Control", "#cfe2ff"},
          {"Decorator", "#e2d9f3"},
          {"SubTree", "#dee2e6"},
          {"Action", "#fff3cd"},
          {"Condition", "#d1e7dd"}};
}

std::string xml_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out.push_back(c);
    }
  }
  return out;
}

cv::Scalar bgr(const std::string& hex) {
  const auto channel = [&](int i) {
    return std::stoi(hex.substr(static_cast<std::size_t>(1 + 2 * i), 2), nullptr, 16);
  };
  return cv::Scalar(channel(2), channel(1), channel(0));
}

std::vector<const bt::TreeNode*> drawn_children(const bt::TreeNode& node) {
  std::vector<const bt::TreeNode*> out;
  if (node.kind() == bt::NodeKind::kControl) {
    for (const bt::TreeNode* c : static_cast<const bt::ControlNode&>(node).children()) out.push_back(c);
  } else if (node.kind() == bt::NodeKind::kDecorator || node.kind() == bt::NodeKind::kSubTree) {
    if (const bt::TreeNode* c = static_cast<const bt::DecoratorNode&>(node).child()) out.push_back(c);
  }
  return out;
}

std::vector<std::string> node_lines(const bt::TreeNode& node) {
  const bool subtree = node.kind() == bt::NodeKind::kSubTree;
  const std::string id = subtree ? static_cast<const bt::SubTreeNode&>(node).subtree_id() : node.type_id();
  std::string title = subtree ? "SubTree " + id : id;
  if (node.name() != id) {
    title += " \"" + node.name() + "\"";
  }
  std::vector<std::string> lines{title};
  for (const auto& [port, binding] : node.config().ports) {
    if (port == "_autoremap" && binding.text == "false") continue;
    lines.push_back(port + ": " + binding.text);
  }
  const bt::NodeConfig& c = node.config();
  for (std::size_t i = 0; i < c.pre_conditions.size(); ++i) {
    if (c.pre_conditions[i]) {
      lines.push_back(std::string(bt::attribute_name(static_cast<bt::PreCondition>(i))) + ": " +
                      c.pre_conditions[i]->code());
    }
  }
  for (std::size_t i = 0; i < c.post_conditions.size(); ++i) {
    if (c.post_conditions[i]) {
      lines.push_back(std::string(bt::attribute_name(static_cast<bt::PostCondition>(i))) + ": " +
                      c.post_conditions[i]->code());
    }
  }
  return lines;
}

}  // namespace

std::string fill_colour(const PictureNode& node, bool by_status) {
  const auto items = legend(by_status);
  if (by_status) {
    switch (node.status.value_or(bt::NodeStatus::kIdle)) {
      case bt::NodeStatus::kIdle: return items[0].colour;
      case bt::NodeStatus::kRunning: return items[1].colour;
      case bt::NodeStatus::kSuccess: return items[2].colour;
      case bt::NodeStatus::kFailure: return items[3].colour;
      case bt::NodeStatus::kSkipped: return items[4].colour;
    }
  }
  for (const LegendItem& item : items) {
    if (item.label == node.category) return item.colour;
  }
  return "#ffffff";
}

std::vector<PictureNode> picture_nodes(const bt::Tree& tree, const std::map<std::string, bt::NodeStatus>& statuses,
                                       bool by_status) {
  std::vector<PictureNode> out;
  // Depth-first from the root; indices assigned as nodes are reached.
  std::function<int(const bt::TreeNode&)> add = [&](const bt::TreeNode& node) {
    const int index = static_cast<int>(out.size());
    out.push_back({std::string(bt::to_string(node.kind())), node_lines(node), {}, std::nullopt});
    if (by_status) {
      const auto it = statuses.find(node.path());
      out.back().status = it == statuses.end() ? bt::NodeStatus::kIdle : it->second;
    }
    for (const bt::TreeNode* child : drawn_children(node)) {
      const int c = add(*child);
      out[static_cast<std::size_t>(index)].children.push_back(c);
    }
    return index;
  };
  add(tree.root_node());
  return out;
}

namespace {

/// The laid-out tree with its legend below: the size both renderings draw on, in pixels.
struct PictureFrame {
  LayoutMetrics metrics;
  TreeLayout layout;
  std::vector<LegendItem> items;
  double width = 0.0, height = 0.0;
};

PictureFrame picture_frame(const std::vector<PictureNode>& nodes, bool by_status) {
  PictureFrame f;
  f.layout = layout_tree(nodes, f.metrics);
  f.items = legend(by_status);
  f.width = std::max(f.layout.width, 20.0 + 150.0 * static_cast<double>(f.items.size()));
  f.height = f.layout.height + kLegendHeightPx;
  return f;
}

}  // namespace

std::string tree_svg(const std::vector<PictureNode>& nodes, bool by_status) {
  const PictureFrame frame = picture_frame(nodes, by_status);
  const LayoutMetrics& m = frame.metrics;
  const TreeLayout& layout = frame.layout;
  const auto& items = frame.items;
  const double width = frame.width, height = frame.height;
  std::string svg = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} {1:.0f}\" "
      "font-family=\"DejaVu Sans Mono, monospace\" font-size=\"12\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n",
      width, height);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const BoxPx& p = layout.boxes[i];
    for (int c : nodes[i].children) {
      const BoxPx& q = layout.boxes[static_cast<std::size_t>(c)];
      const double x0 = p.x + p.width / 2, y0 = p.y + p.height, x1 = q.x + q.width / 2, y1 = q.y;
      const double ym = (y0 + y1) / 2;
      svg += fmt::format(
          "<polyline points=\"{:.1f},{:.1f} {:.1f},{:.1f} {:.1f},{:.1f} {:.1f},{:.1f}\" fill=\"none\" "
          "stroke=\"#555555\"/>\n",
          x0, y0, x0, ym, x1, ym, x1, y1);
    }
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const BoxPx& b = layout.boxes[i];
    const PictureNode& n = nodes[i];
    svg += fmt::format("<g class=\"node\" data-category=\"{}\"{}>\n", n.category,
                       n.status ? fmt::format(" data-status=\"{}\"", bt::to_string(*n.status)) : std::string());
    svg += fmt::format(
        "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" rx=\"6\" fill=\"{}\" "
        "stroke=\"#333333\"/>\n",
        b.x, b.y, b.width, b.height, fill_colour(n, by_status));
    for (std::size_t k = 0; k < n.lines.size(); ++k) {
      svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\"{}>{}</text>\n", b.x + m.padding_px,
                         b.y + m.padding_px + m.line_height_px * (static_cast<double>(k) + 0.75),
                         k == 0 ? " font-weight=\"bold\"" : "", xml_escape(clip_line(n.lines[k], m.max_line_chars)));
    }
    svg += "</g>\n";
  }
  const double ly = layout.height + 6.0;
  for (std::size_t k = 0; k < items.size(); ++k) {
    const double lx = 20.0 + 150.0 * static_cast<double>(k);
    svg += fmt::format(
        "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"16\" height=\"16\" fill=\"{}\" stroke=\"#333333\"/>"
        "<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n",
        lx, ly, items[k].colour, lx + 22, ly + 12, xml_escape(items[k].label));
  }
  svg += "</svg>\n";
  return svg;
}

cv::Mat tree_image(const std::vector<PictureNode>& nodes, bool by_status) {
  const PictureFrame frame = picture_frame(nodes, by_status);
  const LayoutMetrics& m = frame.metrics;
  const TreeLayout& layout = frame.layout;
  const auto& items = frame.items;
  const double width = frame.width, height = frame.height;
  const double s = std::min({1.0, kMaxImageSidePx / width, kMaxImageSidePx / height});
  cv::Mat image(static_cast<int>(std::ceil(height * s)), static_cast<int>(std::ceil(width * s)), CV_8UC3,
                cv::Scalar(255, 255, 255));
  const auto pt = [s](double x, double y) { return cv::Point(cvRound(x * s), cvRound(y * s)); };
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  // Hershey fonts at this size blur when drawn thicker: a title is larger instead of bold.
  const auto text = [&](const std::string& line, double x, double y, double max_width, bool title) {
    double scale = (title ? 0.45 : 0.4) * s;
    int baseline = 0;
    const cv::Size size = cv::getTextSize(line, font, scale, 1, &baseline);
    if (size.width > max_width * s && size.width > 0) scale *= max_width * s / size.width;
    const cv::Scalar ink = title ? cv::Scalar(0, 0, 0) : cv::Scalar(40, 40, 40);
    cv::putText(image, line, pt(x, y), font, scale, ink, 1, cv::LINE_AA);
  };
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const BoxPx& p = layout.boxes[i];
    for (int c : nodes[i].children) {
      const BoxPx& q = layout.boxes[static_cast<std::size_t>(c)];
      const double x0 = p.x + p.width / 2, y0 = p.y + p.height, x1 = q.x + q.width / 2, y1 = q.y;
      const double ym = (y0 + y1) / 2;
      const cv::Scalar grey(85, 85, 85);
      cv::line(image, pt(x0, y0), pt(x0, ym), grey, 1, cv::LINE_AA);
      cv::line(image, pt(x0, ym), pt(x1, ym), grey, 1, cv::LINE_AA);
      cv::line(image, pt(x1, ym), pt(x1, y1), grey, 1, cv::LINE_AA);
    }
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const BoxPx& b = layout.boxes[i];
    cv::rectangle(image, pt(b.x, b.y), pt(b.x + b.width, b.y + b.height), bgr(fill_colour(nodes[i], by_status)),
                  cv::FILLED);
    cv::rectangle(image, pt(b.x, b.y), pt(b.x + b.width, b.y + b.height), cv::Scalar(51, 51, 51), 1);
    for (std::size_t k = 0; k < nodes[i].lines.size(); ++k) {
      text(clip_line(nodes[i].lines[k], m.max_line_chars), b.x + m.padding_px,
           b.y + m.padding_px + m.line_height_px * (static_cast<double>(k) + 0.75), b.width - 2 * m.padding_px, k == 0);
    }
  }
  const double ly = layout.height + 6.0;
  for (std::size_t k = 0; k < items.size(); ++k) {
    const double lx = 20.0 + 150.0 * static_cast<double>(k);
    cv::rectangle(image, pt(lx, ly), pt(lx + 16, ly + 16), bgr(items[k].colour), cv::FILLED);
    cv::rectangle(image, pt(lx, ly), pt(lx + 16, ly + 16), cv::Scalar(51, 51, 51), 1);
    text(items[k].label, lx + 22, ly + 12, 124, false);
  }
  return image;
}

}  // namespace c2f::groot
