#include "app/experiment/friction_corner.hpp"

#include <fmt/format.h>

#include <sstream>
#include <stdexcept>

namespace c2f::app::experiment {

const std::vector<FrictionCorner>& friction_corners() {
  static const std::vector<FrictionCorner> corners{{0.065, 0.3}, {0.065, 1.0}, {0.6, 0.3}, {0.6, 1.0}};
  return corners;
}

void set_friction_corner(sim::Scene& scene, const FrictionCorner& corner) {
  scene.table.friction = corner.first;
  for (sim::ObjectSpec& object : scene.catalogue.objects) object.friction = corner.first;
  scene.tactile.friction = corner.second;
}

std::string friction_argument(const FrictionCorner& corner) {
  return fmt::format("{},{}", corner.first, corner.second);
}

FrictionCorner parse_friction_argument(const std::string& text) {
  const auto bad = [&text](const std::string& why) {
    return std::invalid_argument(fmt::format("--friction '{}': {}", text, why));
  };
  const auto comma = text.find(',');
  if (comma == std::string::npos) throw bad("expected TABLE,SENSOR (e.g. 0.065,0.3)");
  const auto number = [&](const std::string& part, const char* what) {
    std::istringstream in(part);
    double v = 0;
    if (!(in >> v) || !(in >> std::ws).eof()) throw bad(fmt::format("{} friction '{}' is not a number", what, part));
    if (!(v > 0 && v <= 2)) throw bad(fmt::format("{} friction {} must be in (0, 2]", what, v));
    return v;
  };
  return {number(text.substr(0, comma), "object-table"), number(text.substr(comma + 1), "sensor")};
}

bool meets_friction_acceptance(int successes, int trials, double x_mm, double y_mm, std::optional<double> theta_deg) {
  return trials > 0 && successes >= 0.95 * trials && x_mm <= 3.0 && y_mm <= 3.0 && (!theta_deg || *theta_deg <= 2.5);
}

}  // namespace c2f::app::experiment
