#include "sim/tactile_renderer.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "sim/shape_mesh.hpp"

namespace c2f::sim {

namespace {

/// A solid seen from the sensor: its frame, and for prisms the half-spaces n.p <= d with the
/// ray's terms precomputed (the ray origin is affine in the pixel's (y, z)).
struct Solid {
  const ObjectSpec* spec = nullptr;
  ObjectSpec owned;
  Eigen::Isometry3d X_OS;  // sensor frame in the solid's frame
  struct Plane {
    double c0, cy, cz;  // d - n.o = c0 + cy y + cz z
    double denom;       // n.dir
  };
  std::vector<Plane> planes;

  const ObjectSpec& shape() const { return spec ? *spec : owned; }

  /// The planes of the solid (prisms) or of a prism around it (cylinder, sphere: a circumscribed
  /// 16-gon over the height), for rejecting whole blocks of rays (`misses_block`).
  std::vector<Plane> bounds;

  void prepare(double R) {
    const ObjectSpec& s = shape();
    const Eigen::Vector3d o0 = X_OS * Eigen::Vector3d(-R, 0, 0);
    const Eigen::Vector3d ey = X_OS.linear().col(1), ez = X_OS.linear().col(2), dir = X_OS.linear().col(0);
    auto plane = [&](const Eigen::Vector3d& n, double d) {
      return Plane{d - n.dot(o0), -n.dot(ey), -n.dot(ez), n.dot(dir)};
    };
    std::vector<Eigen::Vector2d> fp = s.footprint_m;
    if (!s.is_prism()) {
      constexpr int kSides = 16;
      const double r = s.radius_m / std::cos(3.14159265358979323846 / kSides) * (1 + 1e-9);
      for (int i = 0; i < kSides; ++i) {
        const double a = 2 * 3.14159265358979323846 * i / kSides;
        fp.emplace_back(r * std::cos(a), r * std::sin(a));
      }
    }
    std::vector<Plane>& out = s.is_prism() ? planes : bounds;
    out.push_back(plane({0, 0, 1}, s.height_m));
    out.push_back(plane({0, 0, -1}, 0.0));
    for (std::size_t i = 0; i < fp.size(); ++i) {
      const Eigen::Vector2d e = (fp[(i + 1) % fp.size()] - fp[i]).normalized();
      const Eigen::Vector3d n(e.y(), -e.x(), 0);
      out.push_back(plane(n, n.x() * fp[i].x() + n.y() * fp[i].y()));
    }
    if (s.is_prism()) bounds = planes;
  }

  /// True when no ray with y in [y0, y1] and z in [z0, z1] meets the solid for a ray parameter in
  /// [0, t_max]: one bounding plane has that whole box outside (with a margin for rounding).
  bool misses_block(double y0, double y1, double z0, double z1, double t_max) const {
    for (const Plane& p : bounds) {
      // Inside the plane's half-space: c0 + cy y + cz z - denom t >= 0.
      const double g =
          p.c0 + std::max(p.cy * y0, p.cy * y1) + std::max(p.cz * z0, p.cz * z1) + std::max(0.0, -p.denom * t_max);
      if (g < -1e-9) return true;
    }
    return false;
  }

  /// Entry distance along +x_S from x_S = -R at pixel (y, z), or a negative value for a miss.
  double entry(double y, double z, double R) const {
    if (planes.empty()) {
      const Eigen::Vector3d o = X_OS * Eigen::Vector3d(-R, y, z);
      const auto t = ray_entry(shape(), o, X_OS.linear().col(0));
      return t ? *t : -1.0;
    }
    double t_in = 0, t_out = 1e9;
    for (const Plane& p : planes) {
      const double num = p.c0 + p.cy * y + p.cz * z;
      if (std::abs(p.denom) < 1e-15) {
        if (num < 0) return -1.0;
        continue;
      }
      const double t = num / p.denom;
      if (p.denom < 0)
        t_in = std::max(t_in, t);
      else
        t_out = std::min(t_out, t);
      if (t_in > t_out) return -1.0;
    }
    return t_in;
  }
};

}  // namespace

cv::Mat tactile_depth_map(const CellSnapshot& cell, const Eigen::Isometry3d& X_TS, const TactileRenderOptions& opt,
                          const Eigen::Vector2d& shift_yz_m) {
  const int N = opt.resolution_px;
  const double R = opt.dome_radius_m;
  cv::Mat depth(N, N, CV_64FC1, cv::Scalar(0));
  // Only solids whose bounding sphere reaches the dome can touch it.
  std::vector<Solid> solids;
  const Eigen::Vector3d p_TS = X_TS.translation();
  auto consider = [&](const ObjectSpec& spec, const Eigen::Isometry3d& X_TO, bool own) {
    const double half_h = spec.height_m / 2;
    const Eigen::Vector3d centre = X_TO * Eigen::Vector3d(0, 0, half_h);
    const double bound = std::hypot(spec.bounding_radius_m(), half_h);
    if ((centre - p_TS).norm() > bound + R) return;
    Solid s;
    if (own)
      s.owned = spec;
    else
      s.spec = &spec;
    s.X_OS = X_TO.inverse() * X_TS;
    s.prepare(R);
    solids.push_back(std::move(s));
  };
  for (const ObjectState& o : cell.objects) consider(o.spec, o.X_TableObject, false);
  for (const Wall& w : cell.walls) {
    Eigen::Isometry3d X_TW = Eigen::Isometry3d::Identity();
    X_TW.translate(Eigen::Vector3d(w.pose.x_m, w.pose.y_m, 0));
    X_TW.rotate(Eigen::AngleAxisd(w.pose.theta_rad, Eigen::Vector3d::UnitZ()));
    consider(wall_spec(w), X_TW, true);
  }
  if (solids.empty()) return depth;
  const double pitch = 2 * R / N;
  // Rays are cast only in blocks of pixels that some solid may reach; elsewhere the depth stays
  // 0, exactly what casting would give. A block's rays start at x_S = -R and matter up to the
  // dome's surface, at most x_max (the height of the dome at the block's pixel nearest its axis).
  constexpr int kBlock = 8;
  std::vector<const Solid*> near;
  for (int r0 = 0; r0 < N; r0 += kBlock) {
    const int r1 = std::min(N, r0 + kBlock);
    const double z_hi = R - (r0 + 0.5) * pitch - shift_yz_m.y(), z_lo = R - (r1 - 0.5) * pitch - shift_yz_m.y();
    const double z_near = z_lo > 0 ? z_lo : (z_hi < 0 ? z_hi : 0.0);
    for (int c0 = 0; c0 < N; c0 += kBlock) {
      const int c1 = std::min(N, c0 + kBlock);
      const double y_hi = R - (c0 + 0.5) * pitch - shift_yz_m.x(), y_lo = R - (c1 - 0.5) * pitch - shift_yz_m.x();
      const double y_near = y_lo > 0 ? y_lo : (y_hi < 0 ? y_hi : 0.0);
      const double r2_max = R * R - y_near * y_near - z_near * z_near;
      if (r2_max <= 0) continue;  // the whole block is outside the dome's disc
      const double t_max = R + std::sqrt(r2_max);
      near.clear();
      for (const Solid& s : solids)
        if (!s.misses_block(y_lo, y_hi, z_lo, z_hi, t_max)) near.push_back(&s);
      if (near.empty()) continue;
      for (int row = r0; row < r1; ++row) {
        const double z = R - (row + 0.5) * pitch - shift_yz_m.y();
        double* out = depth.ptr<double>(row);
        for (int col = c0; col < c1; ++col) {
          const double y = R - (col + 0.5) * pitch - shift_yz_m.x();
          const double r2 = R * R - y * y - z * z;
          if (r2 <= 0) continue;
          const double x_dome = std::sqrt(r2);
          // Ray from the back of the dome (x = -R) along +x_S.
          double x_surface = x_dome;
          for (const Solid* s : near) {
            const double t = s->entry(y, z, R);
            if (t >= 0) x_surface = std::min(x_surface, -R + t);
          }
          out[col] = x_dome - x_surface;
        }
      }
    }
  }
  return depth;
}

cv::Mat render_tactile(const CellSnapshot& cell, const Eigen::Isometry3d& X_TS, const TactileRenderOptions& opt,
                       std::mt19937_64& rng) {
  return tactile_image_from_depth(tactile_depth_map(cell, X_TS, opt), opt, rng);
}

cv::Mat apply_membrane_errors(const cv::Mat& depth_m, const MembraneErrors& e, const Eigen::Vector2d& shear_yz_m,
                              double R, cv::Mat& previous_m, std::mt19937_64& rng) {
  const int n = depth_m.rows;
  const double pitch = 2 * R / n;
  cv::Mat d = depth_m.clone();
  if (shear_yz_m.squaredNorm() > 0) {
    // Pixel columns run toward -y_S and rows toward -z_S (tactile_depth_map).
    const cv::Matx23d shift(1, 0, -shear_yz_m.x() / pitch, 0, 1, -shear_yz_m.y() / pitch);
    cv::warpAffine(depth_m, d, shift, depth_m.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  }
  if (e.hysteresis > 0 && previous_m.size() == d.size()) d = cv::max(d, e.hysteresis * previous_m);
  if (e.blur_sigma_px > 0) cv::GaussianBlur(d, d, cv::Size(0, 0), e.blur_sigma_px);
  if (e.gain != 1) d *= e.gain;
  previous_m = d.clone();
  if (e.noise_sigma_m > 0) {
    // Noise on the membrane: the dome's disc (pixels whose centre is inside radius R).
    cv::Mat disc(n, n, CV_8UC1, cv::Scalar(0));
    cv::circle(disc, {(n - 1) * 8, (n - 1) * 8}, n * 8, cv::Scalar(255), cv::FILLED, cv::LINE_8, 4);  // 4 bits: 1/16 px
    cv::Mat noise(d.size(), CV_64FC1);
    cv::RNG cv_rng(rng());
    cv_rng.fill(noise, cv::RNG::NORMAL, 0.0, e.noise_sigma_m);
    cv::add(d, noise, d, disc);
  }
  return cv::max(d, 0.0);
}

cv::Mat tactile_image_from_depth(const cv::Mat& depth, const TactileRenderOptions& opt, std::mt19937_64& rng) {
  cv::Mat image(depth.size(), CV_8UC1, cv::Scalar(0));
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int r = 0; r < depth.rows; ++r) {
    const double* in = depth.ptr<double>(r);
    std::uint8_t* out = image.ptr<std::uint8_t>(r);
    for (int c = 0; c < depth.cols; ++c) {
      double d = in[c];
      if (!(d > 0)) continue;  // 0 (a depth is never negative): the pixel stays 0, no draw
      if (opt.noise_sigma_m > 0) d = std::max(0.0, d + opt.noise_sigma_m * noise(rng));
      out[c] = static_cast<std::uint8_t>(std::lround(255.0 * std::min(d / opt.depth_full_scale_m, 1.0)));
    }
  }
  return image;
}

}  // namespace c2f::sim
