#include "nodes/register_skills.hpp"

#include <fmt/format.h>

#include <cmath>

#include "geometry/units.hpp"
#include "nodes/coarse_reach.hpp"
#include "nodes/initial_push_pose.hpp"
#include "nodes/move_to.hpp"
#include "nodes/push_stage1.hpp"
#include "nodes/push_stage2.hpp"
#include "nodes/push_stage3.hpp"
#include "nodes/relocalise.hpp"
#include "nodes/single_stage_push.hpp"
#include "nodes/vision_push.hpp"

namespace c2f::nodes {

std::string SkillWorkspace::check_target(const geometry::Pose2& p, double sensor_reach_m) const {
  using geometry::m_to_mm;
  if (p.x_m < x_min_m || p.x_m > x_max_m || p.y_m < y_min_m || p.y_m > y_max_m) {
    return fmt::format("target ({:.0f}, {:.0f}) mm is outside the workspace (x {:.0f}..{:.0f} mm, y {:.0f}..{:.0f} mm)",
                       m_to_mm(p.x_m), m_to_mm(p.y_m), m_to_mm(x_min_m), m_to_mm(x_max_m), m_to_mm(y_min_m),
                       m_to_mm(y_max_m));
  }
  const double r = std::hypot(p.x_m, p.y_m);
  if (r > radius_max_m + sensor_reach_m || r < radius_min_m) {
    return fmt::format("target ({:.0f}, {:.0f}) mm is outside the workspace (reach {:.0f}..{:.0f} mm from the base)",
                       m_to_mm(p.x_m), m_to_mm(p.y_m), m_to_mm(radius_min_m), m_to_mm(radius_max_m + sensor_reach_m));
  }
  return {};
}

bool SkillWorkspace::reaches(const geometry::Pose4& X_TableFlange) const {
  const double r = std::hypot(X_TableFlange.x_m, X_TableFlange.y_m);
  return r >= radius_min_m && r <= radius_max_m;
}

namespace {
template <class T>
void add(bt::Factory& f, const std::string& id, const std::shared_ptr<SkillContext>& ctx, const char* description) {
  f.register_builder<T>(
      id,
      [ctx](const std::string& name, const bt::NodeConfig& config) -> std::unique_ptr<bt::TreeNode> {
        return std::make_unique<T>(name, config, ctx);
      },
      description);
}
}  // namespace

void register_skills(bt::Factory& factory, std::shared_ptr<SkillContext> context) {
  if (!context) context = std::make_shared<SkillContext>();
  add<CoarseReach>(factory, "CoarseReach", context, "Vision-guided reach above the object; outputs its pose and size");
  add<InitialPushPose>(factory, "InitialPushPose", context, "Move the sensor into contact with the face to push");
  add<PushStage1>(factory, "PushStage1", context, "Tactile push toward the target until within radius_mm");
  add<PushStage2>(factory, "PushStage2", context,
                  "Tactile push orthogonal to the target orientation onto the target line");
  add<Relocalise>(factory, "Relocalise", context, "Rise and localise the object again with the camera");
  add<PushStage3>(factory, "PushStage3", context, "Re-approach along the target line and push to the target");
  add<SingleStagePush>(factory, "SingleStagePush", context, "Baseline single-stage tactile pusher (Lloyd & Lepora)");
  add<VisionPush>(factory, "VisionPush", context,
                  "Vision-only baseline: one straight push toward the target, no touch");
  add<MoveTo>(factory, "MoveTo", context, "Straight end-effector move to a pose");
  add<Retract>(factory, "Retract", context, "Rise straight up");
  add<ObjectAtPose>(factory, "ObjectAtPose", context, "Vision check: is the object at the target within tolerance?");
}

}  // namespace c2f::nodes
