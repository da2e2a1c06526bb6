#pragma once
// Top-down layout of a tree picture (`c2f tree`): each node is a box of text lines, children
// left to right in order under their parent, the parent centred over them, one row per depth.
// Pure geometry in pixels; tree_picture.hpp draws it.
#include <optional>
#include <string>
#include <vector>

#include "bt/node_status.hpp"

namespace c2f::groot {

struct PictureNode {
  std::string category;                  ///< "Action", "Condition", "Control", "Decorator", "SubTree"
  std::vector<std::string> lines;        ///< first the title (type, name), then one per port
  std::vector<int> children;             ///< indices into the node list, in order
  std::optional<bt::NodeStatus> status;  ///< the trial's final status (--trial), if any
};

struct BoxPx {
  double x = 0.0, y = 0.0;  ///< top-left corner
  double width = 0.0, height = 0.0;
};

struct TreeLayout {
  std::vector<BoxPx> boxes;  ///< one per node, same order
  double width = 0.0, height = 0.0;
};

struct LayoutMetrics {
  double char_width_px = 7.2;  ///< the advance of one character of the monospace font
  double line_height_px = 16.0;
  double padding_px = 8.0;  ///< inside a box, around the text
  double sibling_gap_px = 16.0;
  double row_gap_px = 40.0;
  double margin_px = 20.0;
  std::size_t max_line_chars = 40;  ///< longer lines are cut with "…" by the renderers
};

/// The layout of `nodes`, node 0 being the root. Every node must be reachable once from the root.
TreeLayout layout_tree(const std::vector<PictureNode>& nodes, const LayoutMetrics& metrics = {});

/// `line` cut to at most `max_chars` characters (code points), "..." ending a cut one.
std::string clip_line(const std::string& line, std::size_t max_chars);

}  // namespace c2f::groot
