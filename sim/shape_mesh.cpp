#include "sim/shape_mesh.hpp"

#include <cmath>
#include <limits>

#include "geometry/units.hpp"

namespace c2f::sim {

using geometry::kPi;

std::vector<Face> prism_faces(const std::vector<Eigen::Vector2d>& fp, double h) {
  std::vector<Face> faces;
  const std::size_t n = fp.size();
  Face top{{}, {0, 0, 1}}, bottom{{}, {0, 0, -1}};
  for (std::size_t i = 0; i < n; ++i) top.vertices.emplace_back(fp[i].x(), fp[i].y(), h);
  for (std::size_t i = n; i-- > 0;) bottom.vertices.emplace_back(fp[i].x(), fp[i].y(), 0.0);
  faces.push_back(std::move(top));
  faces.push_back(std::move(bottom));
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = fp[i];
    const Eigen::Vector2d& b = fp[(i + 1) % n];
    const Eigen::Vector2d e = (b - a).normalized();
    Face side{{{a.x(), a.y(), 0}, {b.x(), b.y(), 0}, {b.x(), b.y(), h}, {a.x(), a.y(), h}}, {e.y(), -e.x(), 0}};
    faces.push_back(std::move(side));
  }
  return faces;
}

namespace {

std::vector<Eigen::Vector2d> circle(double r, int segments) {
  std::vector<Eigen::Vector2d> pts;
  for (int k = 0; k < segments; ++k) {
    const double a = 2 * kPi * k / segments;
    pts.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return pts;
}

std::vector<Face> sphere_faces(double r, int segments) {
  const int bands = std::max(4, segments / 2);
  std::vector<Face> faces;
  auto point = [&](int band, int k) {
    const double lat = -kPi / 2 + kPi * band / bands;
    const double lon = 2 * kPi * k / segments;
    return Eigen::Vector3d(r * std::cos(lat) * std::cos(lon), r * std::cos(lat) * std::sin(lon), r + r * std::sin(lat));
  };
  for (int b = 0; b < bands; ++b) {
    for (int k = 0; k < segments; ++k) {
      Face f;
      const Eigen::Vector3d p00 = point(b, k), p01 = point(b, k + 1), p11 = point(b + 1, k + 1), p10 = point(b + 1, k);
      f.vertices = {p00, p01, p11, p10};
      if (b == 0) f.vertices = {p00, p11, p10};
      if (b == bands - 1) f.vertices = {p00, p01, p10};
      const Eigen::Vector3d centre = (p00 + p01 + p11 + p10) / 4 - Eigen::Vector3d(0, 0, r);
      f.normal = centre.normalized();
      faces.push_back(std::move(f));
    }
  }
  return faces;
}

/// Slab clipping of the ray against the half-spaces n.p <= d; returns the entry t.
struct Clip {
  double t_in = 0;
  double t_out = std::numeric_limits<double>::infinity();
  bool add(const Eigen::Vector3d& n, double d, const Eigen::Vector3d& o, const Eigen::Vector3d& dir) {
    const double denom = n.dot(dir);
    const double num = d - n.dot(o);
    if (std::abs(denom) < 1e-15) return num >= 0;
    const double t = num / denom;
    if (denom < 0)
      t_in = std::max(t_in, t);
    else
      t_out = std::min(t_out, t);
    return t_in <= t_out;
  }
};

}  // namespace

std::vector<Face> shape_faces(const ObjectSpec& spec, int segments) {
  if (spec.is_prism()) return prism_faces(spec.footprint_m, spec.height_m);
  if (spec.shape == ShapeKind::kCylinder) return prism_faces(circle(spec.radius_m, segments), spec.height_m);
  return sphere_faces(spec.radius_m, segments);
}

std::optional<double> ray_entry(const ObjectSpec& spec, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  Clip clip;
  if (spec.shape == ShapeKind::kSphere) {
    const Eigen::Vector3d c(0, 0, spec.radius_m);
    const Eigen::Vector3d oc = o - c;
    const double b = oc.dot(d);
    const double cc = oc.squaredNorm() - spec.radius_m * spec.radius_m;
    const double disc = b * b - cc;
    if (disc < 0) return std::nullopt;
    const double s = std::sqrt(disc);
    const double t0 = -b - s, t1 = -b + s;
    if (t1 < 0) return std::nullopt;
    return std::max(t0, 0.0);
  }
  if (!clip.add({0, 0, 1}, spec.height_m, o, d) || !clip.add({0, 0, -1}, 0.0, o, d)) return std::nullopt;
  if (spec.is_prism()) {
    const auto& fp = spec.footprint_m;
    for (std::size_t i = 0; i < fp.size(); ++i) {
      const Eigen::Vector2d e = (fp[(i + 1) % fp.size()] - fp[i]).normalized();
      const Eigen::Vector3d n(e.y(), -e.x(), 0);
      if (!clip.add(n, n.x() * fp[i].x() + n.y() * fp[i].y(), o, d)) return std::nullopt;
    }
    return clip.t_in;
  }
  // Cylinder side: |(o + t d)_xy| <= r.
  const double r = spec.radius_m;
  const double a = d.x() * d.x() + d.y() * d.y();
  const double b = o.x() * d.x() + o.y() * d.y();
  const double c = o.x() * o.x() + o.y() * o.y() - r * r;
  if (a < 1e-15) {
    if (c > 0) return std::nullopt;
  } else {
    const double disc = b * b - a * c;
    if (disc < 0) return std::nullopt;
    const double s = std::sqrt(disc);
    clip.t_in = std::max(clip.t_in, (-b - s) / a);
    clip.t_out = std::min(clip.t_out, (-b + s) / a);
  }
  if (clip.t_in > clip.t_out) return std::nullopt;
  return clip.t_in;
}

}  // namespace c2f::sim
