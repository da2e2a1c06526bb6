#include "app/tactile_data.hpp"

#include <cmath>

#include "geometry/units.hpp"
#include "sim/cell_snapshot.hpp"
#include "sim/tactile_renderer.hpp"

namespace c2f::app {

using geometry::kPi;

const char* contact_kind_name(ContactKind kind) {
  switch (kind) {
    case ContactKind::kFace: return "face";
    case ContactKind::kEdge: return "edge";
    case ContactKind::kCurved: return "curved";
  }
  return "?";
}

robot::TactileCalibration scene_tactile_calibration(const sim::Scene& scene) {
  robot::TactileCalibration c;
  c.p_FlangeDomeCentre_m = scene.tactile.p_FlangeDomeCentre_m;
  c.dome_radius_m = scene.tactile.dome_radius_m;
  c.depth_full_scale_m = scene.tactile.depth_full_scale_m;
  return c;
}

namespace {

Eigen::Vector2d unit(double angle) { return {std::cos(angle), std::sin(angle)}; }
double angle_of(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }

/// The planar object pose that puts the requested contact in front of the sensor, or false.
bool place(const sim::ObjectSpec& spec, ContactKind kind, const Eigen::Vector2d& p_S, double heading, double alpha,
           double penetration, double R, std::mt19937_64& rng, geometry::Pose2& pose) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector2d n_in = unit(heading + alpha);  // from the dome into the object
  const auto& fp = spec.footprint_m;
  const int n = static_cast<int>(fp.size());
  if (kind == ContactKind::kCurved) {
    double distance = R + spec.radius_m - penetration;
    if (spec.shape == sim::ShapeKind::kSphere) {
      const double dz = spec.radius_m - 0.02;  // dome centre at the 20 mm push height
      if (distance <= std::abs(dz)) return false;
      distance = std::sqrt(distance * distance - dz * dz);
    }
    const Eigen::Vector2d c = p_S + distance * n_in;
    pose = {c.x(), c.y(), kPi * u(rng)};
    return true;
  }
  std::uniform_int_distribution<int> pick(0, n - 1);
  const int k = pick(rng);
  if (kind == ContactKind::kFace) {
    const Eigen::Vector2d a = fp[k], b = fp[(k + 1) % n];
    const Eigen::Vector2d edge = b - a;
    const Eigen::Vector2d outward{edge.y(), -edge.x()};  // counter-clockwise footprint
    const double half_face = edge.norm() / 2;
    const double lateral = std::max(0.0, half_face - 0.008) * u(rng);
    const double yaw = heading + alpha + kPi - angle_of(outward);
    // The contact point on the face in the body frame, then the body origin from it.
    const Eigen::Vector2d contact_O = (a + b) / 2 + lateral * edge.normalized();
    const Eigen::Vector2d contact_T = p_S + (R - penetration) * n_in;
    const Eigen::Rotation2Dd rot(yaw);
    const Eigen::Vector2d origin = contact_T - rot * contact_O;
    pose = {origin.x(), origin.y(), yaw};
    return true;
  }
  // Edge: vertex k pointing at the dome, turned within its normal cone.
  const Eigen::Vector2d v = fp[k], prev = fp[(k + n - 1) % n], next = fp[(k + 1) % n];
  const double exterior =
      std::abs(std::atan2((v - prev).x() * (next - v).y() - (v - prev).y() * (next - v).x(), (v - prev).dot(next - v)));
  const Eigen::Vector2d bisector_O = ((v - prev).normalized() - (next - v).normalized());
  const double jitter = 0.7 * exterior / 2 * u(rng);
  // The bisector (outward at the vertex) must point back at the dome: along -n_in.
  const double yaw = heading + alpha + kPi + jitter - angle_of(bisector_O);
  const Eigen::Rotation2Dd rot(yaw);
  const Eigen::Vector2d vertex_T = p_S + (R - penetration) * n_in;
  const Eigen::Vector2d origin = vertex_T - rot * v;
  pose = {origin.x(), origin.y(), yaw};
  return true;
}

}  // namespace

std::vector<TactileSample> make_tactile_samples(const sim::Scene& scene, const std::vector<sim::ObjectSpec>& objects,
                                                int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick_object(0, objects.size() - 1);
  std::uniform_real_distribution<double> unit01(0.0, 1.0), angle(-45.0, 45.0), heading(-kPi, kPi);
  const double R = scene.tactile.dome_radius_m;
  const sim::ErrorModel& realism = scene.realism;
  std::mt19937_64 realism_rng(seed ^ 0x3c6ef372fe94f82bULL);
  std::vector<TactileSample> samples;
  while (static_cast<int>(samples.size()) < n) {
    const sim::ObjectSpec& spec = objects[pick_object(rng)];
    ContactKind kind = ContactKind::kCurved;
    if (spec.is_prism()) kind = unit01(rng) < 0.75 ? ContactKind::kFace : ContactKind::kEdge;
    const double alpha = geometry::deg_to_rad(angle(rng));
    const double wanted_mm = 0.2 + 4.7 * unit01(rng);
    // Flat faces: the depth along x_S is the normal penetration / cos(alpha).
    const double penetration = geometry::mm_to_m(wanted_mm) * (kind == ContactKind::kFace ? std::cos(alpha) : 1.0);
    const geometry::Pose4 flange{0.30, 0.0, 0.07, heading(rng)};
    const Eigen::Isometry3d X_TS = sim::sensor_frame(flange, scene.tactile.p_FlangeDomeCentre_m);
    geometry::Pose2 pose;
    if (!place(spec, kind, X_TS.translation().head<2>(), flange.r_rad, alpha, penetration, R, rng, pose)) continue;

    sim::CellSnapshot cell;
    cell.table = scene.table;
    cell.flange = flange;
    cell.X_TableSensor = X_TS;
    cell.dome_radius_m = R;
    cell.objects.push_back(sim::resting_object(spec, pose));

    sim::TactileRenderOptions options{scene.tactile.resolution_px, R, scene.tactile.depth_full_scale_m,
                                      geometry::mm_to_m(0.04) * unit01(rng)};
    const cv::Mat depth = sim::tactile_depth_map(cell, X_TS, options);
    double max_depth_m = 0;
    cv::minMaxLoc(depth, nullptr, &max_depth_m);
    if (max_depth_m < geometry::mm_to_m(0.2) || max_depth_m > geometry::mm_to_m(4.9)) continue;
    TactileSample s;
    if (realism.ideal()) {
      s.image = sim::render_tactile(cell, X_TS, options, rng);
    } else {
      // The realism model's membrane errors, from a stream of their own, so both profiles see the
      // same contacts: the sensor's gain error, the shear of a tangential load up to mu times the
      // normal load (soft dome, k x depth), blur and noise. No previous image (no hysteresis).
      std::normal_distribution<double> n01(0.0, 1.0);
      const double normal_n = scene.tactile.stiffness_n_m * max_depth_m;
      const double tangential_n = scene.tactile.friction * normal_n * (2 * unit01(realism_rng) - 1);
      const Eigen::Vector2d shear(realism.tactile_shear_m_per_n * tangential_n, 0.0);
      const sim::MembraneErrors membrane{realism.tactile_noise_m, realism.tactile_blur_px,
                                         1.0 + realism.tactile_gain_frac * n01(realism_rng), 0.0};
      cv::Mat previous;
      const cv::Mat reported = sim::apply_membrane_errors(depth, membrane, shear, R, previous, realism_rng);
      s.image = sim::tactile_image_from_depth(reported, options, rng);
    }
    s.depth_mm = geometry::m_to_mm(max_depth_m);
    s.angle_deg = geometry::rad_to_deg(alpha);
    s.kind = kind;
    s.object = spec.name;
    samples.push_back(std::move(s));
  }
  return samples;
}

}  // namespace c2f::app
