#pragma once
// The realism model of the simulated work cell (docs/realism.md): the errors a real cell makes
// that an ideal simulator does not. A scene's <Realism profile="ideal|realistic" .../> picks the
// profile's defaults and overrides single sources; every source is zero in the ideal profile,
// which then reproduces the idealised simulator bit for bit. The per-trial draws are pure
// functions of the model and the trial's seed.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "sim/catalogue.hpp"

namespace c2f::sim {

enum class RealismProfile { kIdeal, kRealistic };

const char* profile_name(RealismProfile profile);
/// "ideal" or "realistic"; nullopt otherwise.
std::optional<RealismProfile> parse_profile(const std::string& name);

struct ErrorModel;
/// The name of the model in force: the profile's name, with "+overrides" when some source differs
/// from the profile's default (e.g. "ideal+overrides").
std::string realism_label(const ErrorModel& model);

/// Magnitudes of each error source, SI units. "σ" is the standard deviation of a zero-mean
/// Gaussian drawn per trial (or per move / per image where stated).
struct ErrorModel {
  RealismProfile profile = RealismProfile::kIdeal;
  double hand_eye_m = 0;               ///< σ per axis: camera mount translation vision believes vs rendered
  double hand_eye_rad = 0;             ///< σ per axis: camera mount rotation error
  double focal_frac = 0;               ///< σ of the relative focal length error (fx and fy together)
  double principal_px = 0;             ///< σ per axis of the principal point error
  double distortion_k1 = 0;            ///< the lens's radial distortion k1 (fixed); vision assumes none
  double arm_repeat_m = 0;             ///< σ per axis (x, y, z) of each move's end point
  double arm_bias_m = 0;               ///< σ per axis (x, y, z) of the per-trial offset of the true end effector
  double arm_bias_rad = 0;             ///< σ of the per-trial rotation about the base axis (and of r)
  double camera_latency_s = 0;         ///< images show the world this long ago
  double tactile_latency_s = 0;        ///< tactile images show the contact this long ago
  double command_latency_s = 0;        ///< motion commands take effect this much later
  double tactile_noise_m = 0;          ///< σ of depth noise on every pixel of the dome, per image
  double tactile_blur_px = 0;          ///< σ (pixels) of the membrane's Gaussian blur
  double tactile_shear_m_per_n = 0;    ///< image shift per newton of tangential load
  double tactile_hysteresis = 0;       ///< fraction of the previous image's depth that persists
  double tactile_gain_frac = 0;        ///< σ of the per-trial depth scale error of the sensor
  double sensor_mount_m = 0;           ///< σ per axis of the dome's true offset vs its calibration
  double object_size_m = 0;            ///< σ of each object's size error (its bounding radius)
  double friction_field_frac = 0;      ///< RMS relative variation of the table's friction over the area
  double shadow_frac = 0;              ///< share of the light an object's shadow on the table takes away
  double table_texture_frac = 0;       ///< contrast (amplitude of the relative brightness) of the table's texture
  double end_effector_drawn = 0;       ///< 1: the camera image shows the end effector where it is in view
  double glass_transparency_frac = 0;  ///< share of what lies behind a glass object that shows through it

  /// True when every source is zero: the simulator is the idealised one.
  bool ideal() const;
  bool operator==(const ErrorModel&) const = default;
};

/// One attribute of <Realism>: its XML name (with unit), the XML-unit to SI factor, the
/// member it sets. The table of all of them drives parsing, overriding and the docs' list.
struct RealismAttribute {
  const char* name;
  double to_si;
  double ErrorModel::*member;
  bool non_negative;  ///< false: any sign (distortion_k1)
};
const std::vector<RealismAttribute>& realism_attributes();

/// The profile's defaults (ideal: all zero; realistic: docs/realism.md's table).
ErrorModel profile_defaults(RealismProfile profile);

/// A profile's defaults with explicit attributes (XML names and units) on top. Throws
/// std::invalid_argument naming an unknown attribute or a negative magnitude.
ErrorModel make_error_model(RealismProfile profile, const std::vector<std::pair<std::string, double>>& overrides);

/// The table's friction coefficient over the work area: mu(x, y) = mu0 (1 + a f(x, y)), f a sum
/// of three seeded plane waves (wavelengths 0.1-0.4 m) with unit RMS; clamped to >= 0.
struct FrictionField {
  double amplitude = 0;                    ///< a: RMS relative variation
  std::array<Eigen::Vector3d, 3> waves{};  ///< (kx rad/m, ky rad/m, phase rad)
  /// The factor 1 + a f(x, y) (>= 0); exactly 1 when amplitude is 0.
  double scale(double x_m, double y_m) const;
};

/// One trial's draws from an ErrorModel.
struct TrialErrors {
  /// The true camera mount relative to the believed one: X_FlangeCamera_true = X_FlangeCamera * this.
  Eigen::Isometry3d X_CameraBelievedTrue = Eigen::Isometry3d::Identity();
  double focal_scale = 1;
  Eigen::Vector2d principal_offset_px = Eigen::Vector2d::Zero();
  /// Per-trial arm offset: the true flange is Rz(bias_r) p + bias_p, r + bias_r.
  Eigen::Vector3d arm_bias_m = Eigen::Vector3d::Zero();
  double arm_bias_rad = 0;
  Eigen::Vector3d sensor_mount_m = Eigen::Vector3d::Zero();
  double tactile_gain = 1;
  /// Size error of each object (bounding radius, metres), scene order.
  std::vector<double> object_size_m;
  FrictionField friction_field;
};

/// Draws a trial's errors, deterministically from `seed` (and independent of the scene's other
/// random draws). Every draw is made whatever the magnitudes, so one source's draw does not
/// depend on which others are zero.
TrialErrors draw_trial_errors(const ErrorModel& model, std::uint64_t seed, std::size_t object_count);

/// `spec` scaled uniformly so that its bounding radius grows by `delta_m` (the object's size
/// tolerance); mass and friction unchanged. delta 0 returns it unchanged.
ObjectSpec resized(const ObjectSpec& spec, double delta_m);

/// A move's repeatability error (x, y, z), drawn from `rng`.
Eigen::Vector3d draw_repeat_error(const ErrorModel& model, std::mt19937_64& rng);

}  // namespace c2f::sim
