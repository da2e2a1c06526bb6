#include "sim/cell_snapshot.hpp"

#include <cmath>

namespace c2f::sim {

geometry::Pose2 ObjectState::planar() const {
  const Eigen::Vector3d x_axis = X_TableObject.linear().col(0);
  return {X_TableObject.translation().x(), X_TableObject.translation().y(), std::atan2(x_axis.y(), x_axis.x())};
}

ObjectState resting_object(const ObjectSpec& spec, const geometry::Pose2& pose) {
  ObjectState o;
  o.name = spec.name;
  o.spec = spec;
  o.X_TableObject.translate(Eigen::Vector3d(pose.x_m, pose.y_m, 0));
  o.X_TableObject.rotate(Eigen::AngleAxisd(pose.theta_rad, Eigen::Vector3d::UnitZ()));
  return o;
}

ObjectSpec wall_spec(const Wall& w) {
  ObjectSpec s;
  s.name = w.name;
  s.shape = ShapeKind::kBox;
  s.size_x_m = w.length_m;
  s.size_y_m = w.thickness_m;
  s.height_m = w.height_m;
  const double hx = w.length_m / 2, hy = w.thickness_m / 2;
  s.footprint_m = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  s.mass_kg = 1;
  s.colour = {95, 100, 105};
  return s;
}

Eigen::Isometry3d sensor_frame(const geometry::Pose4& flange, const Eigen::Vector3d& p_FlangeDomeCentre_m) {
  Eigen::Isometry3d X = geometry::to_isometry(flange);
  X.translate(p_FlangeDomeCentre_m);
  return X;
}

}  // namespace c2f::sim
