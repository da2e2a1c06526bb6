#include "app/sim_picture.hpp"

#include <algorithm>
#include <map>

namespace c2f::app {

cv::Mat render_picture(const sim::SimRobot& robot, const std::vector<SimRecorder::Point>& trail,
                       const std::vector<std::optional<geometry::Pose2>>& targets,
                       const sim::OverviewCaption& caption) {
  // BGR: grey, red, blue, green.
  const cv::Scalar stage_colour[4] = {{150, 150, 150}, {0, 0, 230}, {230, 60, 0}, {0, 170, 0}};
  const char* const stage_label[4] = {"object path, other", "object path, stage 1", "object path, stage 2",
                                      "object path, stage 3"};
  std::vector<sim::Overlay> overlays;
  for (int stage = 1; stage <= 3; ++stage) overlays.push_back({{}, stage_colour[stage], 2, true, stage_label[stage]});
  std::map<std::size_t, Eigen::Vector2d> last;
  for (const SimRecorder::Point& p : trail) {
    auto it = last.find(p.object);
    if (it == last.end()) {
      last[p.object] = p.p;
      continue;
    }
    if ((p.p - it->second).norm() < 0.004) continue;
    const int stage = std::clamp(p.stage, 0, 3);
    overlays.push_back({{it->second, p.p}, stage_colour[stage], 2, true, stage_label[stage]});
    it->second = p.p;
  }
  std::vector<sim::PoseMarker> markers;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (!targets[i]) continue;
    markers.push_back(
        {robot.world().object_spec(i), *targets[i], sim::kTargetColour, robot.world().object_name(i) + " target"});
  }
  sim::OverviewCaption titled = caption;  // every picture names the realism profile in force
  titled.title += (titled.title.empty() ? "realism " : ", realism ") + sim::realism_label(robot.realism());
  return sim::render_overview(robot.world().snapshot(), overlays, markers, titled);
}

}  // namespace c2f::app
