#pragma once
// Random tactile contacts in simulation for the contact-pose estimators (issue 4): faces, edges
// (vertices of the footprint) and curved surfaces of every catalogue object, depth 0-5 mm, angle
// ±45°, lateral offsets. Labels are exact: the angle by construction, the depth from the
// noise-free depth map (max indentation along x_S).
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "robot/robot.hpp"
#include "sim/scene.hpp"

namespace c2f::app {

enum class ContactKind { kFace, kEdge, kCurved };
const char* contact_kind_name(ContactKind kind);

struct TactileSample {
  cv::Mat image;  ///< 8-bit, the sim's convention, with noise
  double depth_mm = 0;
  double angle_deg = 0;
  ContactKind kind = ContactKind::kFace;
  std::string object;
};

/// Draws contacts until `n` usable ones (depth 0.2-4.9 mm) are made. Deterministic for a seed.
std::vector<TactileSample> make_tactile_samples(const sim::Scene& scene, const std::vector<sim::ObjectSpec>& objects,
                                                int n, std::uint64_t seed);

robot::TactileCalibration scene_tactile_calibration(const sim::Scene& scene);

}  // namespace c2f::app
