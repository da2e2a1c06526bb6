// Face count and orientation on images the simulator's camera renders (faceted, shaded, noisy)
// of the catalogue's objects, seen from the bottleneck (90 mm above the top, above the centre).
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/units.hpp"
#include "perception/localisation.hpp"
#include "perception/outline_polygon.hpp"
#include "sim/camera_renderer.hpp"
#include "sim/catalogue.hpp"
#include "synthetic.hpp"

using namespace c2f;
using geometry::deg_to_rad;

namespace {

const sim::ObjectSpec& object(const std::string& name) {
  static const sim::Catalogue catalogue = sim::load_catalogue(C2F_SOURCE_DIR "/sim/objects.xml");
  static const sim::Catalogue unseen = sim::load_catalogue(C2F_SOURCE_DIR "/tests/perception/data/unseen_objects.xml");
  const sim::ObjectSpec* spec = catalogue.find(name);
  if (!spec) spec = unseen.find(name);
  if (!spec) throw std::runtime_error("no catalogue object " + name);
  return *spec;
}

/// `spec` at (0.3, 0.02, yaw) seen from above its centre, camera yawed by `ee_r_rad`.
perception::ObjectObservation look_at(const sim::ObjectSpec& spec, double yaw_rad, double ee_r_rad,
                                      std::uint64_t seed) {
  const robot::CameraCalibration camera = perception::synth::test_camera();
  const geometry::Pose2 pose{0.3, 0.02, yaw_rad};
  sim::CellSnapshot cell;
  sim::ObjectState o;
  o.name = spec.name;
  o.spec = spec;
  o.X_TableObject.translate(Eigen::Vector3d(pose.x_m, pose.y_m, 0));
  o.X_TableObject.rotate(Eigen::AngleAxisd(pose.theta_rad, Eigen::Vector3d::UnitZ()));
  cell.objects.push_back(o);
  const geometry::Pose4 ee{pose.x_m, pose.y_m, spec.height_m + 0.09, ee_r_rad};
  cell.flange = ee;
  sim::CameraRenderer renderer({2.0, 0.08}, seed);
  const cv::Mat image = renderer.render(cell, camera.intrinsics, perception::camera_pose(camera, ee));
  const auto blob = perception::select_blob(perception::segment_objects(image));
  if (!blob) throw std::runtime_error("no blob for " + spec.name);
  const double outline_m = spec.shape == sim::ShapeKind::kSphere ? spec.radius_m : spec.height_m;
  return perception::locate_object(*blob, camera, ee, outline_m);
}

struct Case {
  const char* name;
  int faces;
};

}  // namespace

TEST(CatalogueOrientation, FacesAndThetaInTheCatalogueFrame) {
  for (const Case c : {Case{"cuboid", 4}, Case{"long_box", 4}, Case{"hexagon", 6}, Case{"octagon", 8},
                       Case{"pentagon", 5}, Case{"glass_jar", 0}, Case{"can", 0}, Case{"apple", 0}}) {
    const sim::ObjectSpec& spec = object(c.name);
    std::uint64_t seed = 1;
    for (double yaw_deg : {0.0, 13.0, 37.0, -71.0, 150.0}) {
      for (double ee_r_deg : {0.0, 25.0}) {
        const auto obs = look_at(spec, deg_to_rad(yaw_deg), deg_to_rad(ee_r_deg), seed++);
        EXPECT_EQ(obs.faces, c.faces) << c.name << " yaw " << yaw_deg << " ee " << ee_r_deg;
        if (const auto period = spec.symmetry()) {
          // A face normal of the catalogue's frame, modulo the object's symmetry (at most 180°:
          // a long box's two x faces look alike).
          const auto e = geometry::symmetric_angle_error(obs.pose.theta_rad, deg_to_rad(yaw_deg),
                                                         std::min(*period, geometry::kPi));
          EXPECT_LT(std::abs(*e), deg_to_rad(1.0)) << c.name << " yaw " << yaw_deg << " ee " << ee_r_deg;
        }
      }
    }
  }
}
