#include "sim/scene.hpp"

#include <fmt/format.h>
#include <tinyxml2.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "geometry/units.hpp"

namespace c2f::sim {

using geometry::deg_to_rad;
using geometry::mm_to_m;

const NamedPose* Scene::find_initial_pose(const std::string& n) const {
  for (const auto& p : initial_poses)
    if (p.name == n) return &p;
  return nullptr;
}

const NamedPose* Scene::find_target(const std::string& n) const {
  for (const auto& p : targets)
    if (p.name == n) return &p;
  return nullptr;
}

namespace {

using tinyxml2::XMLElement;

/// "x;y;theta" in mm;mm;deg.
geometry::Pose2 pose2_attr(const XmlSource& src, const XMLElement& e, const char* name) {
  const auto v = tuple_attr(src, e, name, 3);
  return {mm_to_m(v[0]), mm_to_m(v[1]), deg_to_rad(v[2])};
}

Eigen::Vector3d vec3_mm_attr(const XmlSource& src, const XMLElement& e, const char* name,
                             const Eigen::Vector3d& default_m) {
  if (!e.Attribute(name)) return default_m;
  const auto v = tuple_attr(src, e, name, 3);
  return {mm_to_m(v[0]), mm_to_m(v[1]), mm_to_m(v[2])};
}

double positive(const XmlSource& src, const XMLElement& e, const char* name, double default_value) {
  const double v = number_attr(src, e, name, default_value);
  if (!(v > 0)) src.fail(e, name, fmt::format("must be > 0, got {}", v));
  return v;
}

void parse_table(const XmlSource& src, const XMLElement& e, TableSpec& t) {
  check_attributes(src, e, {"x_min_mm", "x_max_mm", "y_min_mm", "y_max_mm", "friction", "colour"});
  t.x_min_m = mm_to_m(number_attr(src, e, "x_min_mm", 100));
  t.x_max_m = mm_to_m(number_attr(src, e, "x_max_mm", 500));
  t.y_min_m = mm_to_m(number_attr(src, e, "y_min_mm", -250));
  t.y_max_m = mm_to_m(number_attr(src, e, "y_max_mm", 250));
  if (t.x_min_m >= t.x_max_m) src.fail(e, "x_max_mm", "must be greater than x_min_mm");
  if (t.y_min_m >= t.y_max_m) src.fail(e, "y_max_mm", "must be greater than y_min_mm");
  t.friction = number_attr(src, e, "friction", 0.5);
  if (t.friction < 0) src.fail(e, "friction", "must be >= 0");
  if (auto c = text_attr(e, "colour")) {
    unsigned r = 0, g = 0, b = 0;
    if (c->size() != 7 || std::sscanf(c->c_str(), "#%2x%2x%2x", &r, &g, &b) != 3)
      src.fail(e, "colour", fmt::format("expected '#rrggbb', got '{}'", *c));
    t.colour = {double(b), double(g), double(r)};
  }
}

void parse_object(const XmlSource& src, const XMLElement& e, Scene& s) {
  check_attributes(src, e, {"name", "type", "x_mm", "y_mm", "theta_deg"});
  SceneObject o;
  o.defined_at = src.where(e);
  o.type = required_text(src, e, "type");
  if (!s.catalogue.find(o.type))
    src.fail(e, "type",
             fmt::format("unknown object '{}' (catalogue {}: {})", o.type, s.catalogue.path, s.catalogue.names()));
  o.name = text_attr(e, "name").value_or(o.type);
  for (const auto& other : s.objects)
    if (other.name == o.name) src.fail(e, "name", fmt::format("duplicate object name '{}'", o.name));
  o.x_m = range_attr(src, e, "x_mm").scaled(1e-3);
  o.y_m = range_attr(src, e, "y_mm").scaled(1e-3);
  o.theta_rad = range_attr(src, e, "theta_deg", Range{0, 0}).scaled(deg_to_rad(1));
  s.objects.push_back(o);
}

void parse_wall(const XmlSource& src, const XMLElement& e, Scene& s) {
  check_attributes(src, e, {"name", "pose", "length_mm", "thickness_mm", "height_mm"});
  Wall w;
  w.name = text_attr(e, "name").value_or(fmt::format("wall{}", s.walls.size()));
  w.pose = pose2_attr(src, e, "pose");
  w.length_m = mm_to_m(positive(src, e, "length_mm", 0));
  w.thickness_m = mm_to_m(positive(src, e, "thickness_mm", 10));
  w.height_m = mm_to_m(positive(src, e, "height_mm", 50));
  s.walls.push_back(w);
}

/// An open box: four walls around an inner rectangle, with a centred gap of `opening_mm` in the
/// side named by `opening` (+x, -x, +y, -y in the box frame; a gap as wide as the side removes it).
void parse_box(const XmlSource& src, const XMLElement& e, Scene& s) {
  check_attributes(src, e,
                   {"name", "pose", "inner_x_mm", "inner_y_mm", "wall_mm", "height_mm", "opening", "opening_mm"});
  const std::string name = text_attr(e, "name").value_or("box");
  const geometry::Pose2 X_TB = pose2_attr(src, e, "pose");
  const double ix = mm_to_m(positive(src, e, "inner_x_mm", 0));
  const double iy = mm_to_m(positive(src, e, "inner_y_mm", 0));
  const double t = mm_to_m(positive(src, e, "wall_mm", 10));
  const double h = mm_to_m(positive(src, e, "height_mm", 50));
  const std::string opening = text_attr(e, "opening").value_or("-x");
  if (opening != "+x" && opening != "-x" && opening != "+y" && opening != "-y")
    src.fail(e, "opening", fmt::format("expected +x, -x, +y or -y, got '{}'", opening));
  // Sides: (centre in box frame, length, rotation, name suffix).
  struct Side {
    std::string id;
    Eigen::Vector2d c;
    double len;
    double rot;
  };
  const std::vector<Side> sides{{"+x", {ix / 2 + t / 2, 0}, iy + 2 * t, geometry::kPi / 2},
                                {"-x", {-ix / 2 - t / 2, 0}, iy + 2 * t, geometry::kPi / 2},
                                {"+y", {0, iy / 2 + t / 2}, ix, 0},
                                {"-y", {0, -iy / 2 - t / 2}, ix, 0}};
  for (const auto& side : sides) {
    auto add = [&](Eigen::Vector2d c, double len, const std::string& suffix) {
      if (len <= 1e-6) return;
      Wall w;
      w.name = name + "_" + suffix;
      w.pose = geometry::compose(X_TB, {c.x(), c.y(), side.rot});
      w.length_m = len;
      w.thickness_m = t;
      w.height_m = h;
      s.walls.push_back(w);
    };
    const std::string suffix = side.id == "+x" ? "px" : side.id == "-x" ? "nx" : side.id == "+y" ? "py" : "ny";
    if (side.id != opening) {
      add(side.c, side.len, suffix);
      continue;
    }
    const double inner_len = side.id[1] == 'x' ? iy : ix;
    const double gap = mm_to_m(number_attr(src, e, "opening_mm", inner_len * 1e3));
    if (gap <= 0 || gap > inner_len + 1e-9) src.fail(e, "opening_mm", "must be in (0, inner side length]");
    const double stub = (side.len - gap) / 2;
    const Eigen::Vector2d along = side.id[1] == 'x' ? Eigen::Vector2d(0, 1) : Eigen::Vector2d(1, 0);
    add(side.c + along * (gap / 2 + stub / 2), stub, suffix + "_a");
    add(side.c - along * (gap / 2 + stub / 2), stub, suffix + "_b");
  }
}

void parse_camera(const XmlSource& src, const XMLElement& e, CameraSpec& c) {
  check_attributes(src, e, {"width_px", "height_px", "fov_deg", "offset_mm", "noise_sigma", "lighting_variation"});
  c.width_px = int_attr(src, e, "width_px", 256);
  c.height_px = int_attr(src, e, "height_px", 256);
  if (c.width_px < 16 || c.width_px > 4096) src.fail(e, "width_px", "must be 16..4096");
  if (c.height_px < 16 || c.height_px > 4096) src.fail(e, "height_px", "must be 16..4096");
  const double fov = number_attr(src, e, "fov_deg", 60);
  if (fov <= 1 || fov >= 170) src.fail(e, "fov_deg", "must be in (1, 170) degrees");
  c.fov_rad = deg_to_rad(fov);
  c.p_FlangeCamera_m = vec3_mm_attr(src, e, "offset_mm", c.p_FlangeCamera_m);
  c.noise_sigma = number_attr(src, e, "noise_sigma", c.noise_sigma);
  c.lighting_variation = number_attr(src, e, "lighting_variation", c.lighting_variation);
  if (c.noise_sigma < 0) src.fail(e, "noise_sigma", "must be >= 0");
  if (c.lighting_variation < 0 || c.lighting_variation > 0.5) src.fail(e, "lighting_variation", "must be in [0, 0.5]");
}

void parse_tactile(const XmlSource& src, const XMLElement& e, TactileSpec& t) {
  check_attributes(src, e,
                   {"resolution_px", "dome_radius_mm", "full_scale_mm", "offset_mm", "stiffness_n_m", "damping_n_s_m",
                    "friction", "noise_mm"});
  t.resolution_px = int_attr(src, e, "resolution_px", 64);
  if (t.resolution_px < 8 || t.resolution_px > 256) src.fail(e, "resolution_px", "must be 8..256");
  t.dome_radius_m = mm_to_m(positive(src, e, "dome_radius_mm", 20));
  t.depth_full_scale_m = mm_to_m(positive(src, e, "full_scale_mm", 5));
  t.p_FlangeDomeCentre_m = vec3_mm_attr(src, e, "offset_mm", t.p_FlangeDomeCentre_m);
  t.stiffness_n_m = positive(src, e, "stiffness_n_m", t.stiffness_n_m);
  t.damping_n_s_m = positive(src, e, "damping_n_s_m", t.damping_n_s_m);
  t.friction = number_attr(src, e, "friction", t.friction);
  if (t.friction < 0) src.fail(e, "friction", "must be >= 0");
  t.noise_sigma_m = mm_to_m(number_attr(src, e, "noise_mm", 0.02));
  if (t.noise_sigma_m < 0) src.fail(e, "noise_mm", "must be >= 0");
}

void parse_arm(const XmlSource& src, const XMLElement& e, ArmSpec& a) {
  check_attributes(src, e,
                   {"home", "max_speed_mm_s", "max_accel_mm_s2", "max_angular_speed_deg_s", "max_angular_accel_deg_s2",
                    "push_height_mm"});
  if (e.Attribute("home")) {
    const auto v = tuple_attr(src, e, "home", 4);
    a.home = {mm_to_m(v[0]), mm_to_m(v[1]), mm_to_m(v[2]), deg_to_rad(v[3])};
  }
  a.max_speed_m_s = mm_to_m(positive(src, e, "max_speed_mm_s", 300));
  a.max_accel_m_s2 = mm_to_m(positive(src, e, "max_accel_mm_s2", 1500));
  a.max_angular_speed_rad_s = deg_to_rad(positive(src, e, "max_angular_speed_deg_s", 170));
  a.max_angular_accel_rad_s2 = deg_to_rad(positive(src, e, "max_angular_accel_deg_s2", 850));
  a.push_height_m = mm_to_m(positive(src, e, "push_height_mm", 20));
}

void parse_realism(const XmlSource& src, const XMLElement& e, Scene& s) {
  std::vector<std::string> allowed{"profile"};
  for (const RealismAttribute& a : realism_attributes()) allowed.emplace_back(a.name);
  check_attributes(src, e, allowed);
  const std::string name = text_attr(e, "profile").value_or("realistic");
  const std::optional<RealismProfile> profile = parse_profile(name);
  if (!profile) src.fail(e, "profile", fmt::format("expected 'ideal' or 'realistic', got '{}'", name));
  s.realism_overrides.clear();
  for (const RealismAttribute& a : realism_attributes()) {
    if (!e.Attribute(a.name)) continue;
    const double v = number_attr(src, e, a.name);
    if (a.non_negative && v < 0) src.fail(e, a.name, fmt::format("must be >= 0, got {}", v));
    s.realism_overrides.emplace_back(a.name, v);
  }
  s.realism = make_error_model(*profile, s.realism_overrides);
}

void parse_blackboard(const XmlSource& src, const XMLElement& e, Scene& s) {
  check_attributes(src, e, {});
  for (const auto* c = e.FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
    if (std::string(c->Name()) != "Entry") src.fail(*c, "", "expected <Entry key=... value=.../>");
    check_attributes(src, *c, {"key", "value"});
    const std::string key = required_text(src, *c, "key");
    auto value = text_attr(*c, "value");
    if (!value) src.fail(*c, "value", "required attribute is missing");
    s.blackboard.emplace_back(key, *value);
  }
}

std::string resolve(const std::string& scene_path, const std::string& rel) {
  const std::filesystem::path p(rel);
  if (p.is_absolute()) return rel;
  return (std::filesystem::path(scene_path).parent_path() / p).lexically_normal().string();
}

}  // namespace

Scene load_scene(const std::string& path) {
  tinyxml2::XMLDocument doc;
  load_xml(doc, path);
  const XmlSource src{path};
  const XMLElement* root = doc.RootElement();
  if (std::string(root->Name()) != "Scene") src.fail(*root, "", "expected root element <Scene>");
  check_attributes(src, *root, {"name", "seed", "step_ms", "solver_iterations"});
  Scene s;
  s.path = path;
  s.name = text_attr(*root, "name").value_or(std::filesystem::path(path).stem().string());
  const double seed = number_attr(src, *root, "seed", 1);
  if (seed < 0 || seed != std::floor(seed)) src.fail(*root, "seed", "must be a non-negative integer");
  s.seed = static_cast<std::uint64_t>(seed);
  const double step_ms = number_attr(src, *root, "step_ms", 1);
  if (step_ms < 0.1 || step_ms > 10) src.fail(*root, "step_ms", "must be in [0.1, 10] ms");
  s.step_s = step_ms * 1e-3;
  s.solver_iterations = int_attr(src, *root, "solver_iterations", s.solver_iterations);
  if (s.solver_iterations < 1 || s.solver_iterations > 500) src.fail(*root, "solver_iterations", "must be 1..500");

  const XMLElement* cat = root->FirstChildElement("Catalogue");
  const std::string cat_path = cat ? resolve(path, required_text(src, *cat, "path")) : resolve(path, "../objects.xml");
  try {
    s.catalogue = load_catalogue(cat_path);
  } catch (const InputError& err) {
    if (cat) throw InputError(fmt::format("{}: <Catalogue> 'path': {}", src.where(*cat), err.what()));
    throw;
  }
  for (const XMLElement* e = root->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag == "Catalogue")
      check_attributes(src, *e, {"path"});
    else if (tag == "Table")
      parse_table(src, *e, s.table);
    else if (tag == "Object")
      parse_object(src, *e, s);
    else if (tag == "Wall")
      parse_wall(src, *e, s);
    else if (tag == "Box")
      parse_box(src, *e, s);
    else if (tag == "InitialPose" || tag == "Target") {
      check_attributes(src, *e, {"name", "pose"});
      NamedPose np{required_text(src, *e, "name"), pose2_attr(src, *e, "pose")};
      auto& list = tag == "Target" ? s.targets : s.initial_poses;
      for (const auto& other : list)
        if (other.name == np.name) src.fail(*e, "name", fmt::format("duplicate {} '{}'", tag, np.name));
      list.push_back(np);
    } else if (tag == "Perturbation") {
      check_attributes(src, *e, {"x_mm", "y_mm", "theta_deg"});
      s.perturbation = {mm_to_m(number_attr(src, *e, "x_mm", 0)), mm_to_m(number_attr(src, *e, "y_mm", 0)),
                        deg_to_rad(number_attr(src, *e, "theta_deg", 0))};
    } else if (tag == "Randomisation") {
      check_attributes(src, *e, {"friction_scale", "mass_scale"});
      s.randomisation.friction_scale = range_attr(src, *e, "friction_scale", Range{1, 1});
      s.randomisation.mass_scale = range_attr(src, *e, "mass_scale", Range{1, 1});
      if (s.randomisation.friction_scale.lo < 0) src.fail(*e, "friction_scale", "must be >= 0");
      if (s.randomisation.mass_scale.lo <= 0) src.fail(*e, "mass_scale", "must be > 0");
    } else if (tag == "Camera")
      parse_camera(src, *e, s.camera);
    else if (tag == "Tactile")
      parse_tactile(src, *e, s.tactile);
    else if (tag == "Arm")
      parse_arm(src, *e, s.arm);
    else if (tag == "Blackboard")
      parse_blackboard(src, *e, s);
    else if (tag == "Realism")
      parse_realism(src, *e, s);
    else
      src.fail(*e, "",
               "unknown element (known: Catalogue, Table, Object, Wall, Box, InitialPose, Target, "
               "Perturbation, Randomisation, Camera, Tactile, Arm, Blackboard, Realism)");
  }
  if (s.objects.empty()) src.fail(*root, "", "scene has no <Object>");
  return s;
}

void set_object_type(Scene& scene, std::size_t index, const std::string& type) {
  if (index >= scene.objects.size()) throw InputError(fmt::format("{}: no object #{} in the scene", scene.path, index));
  if (!scene.catalogue.find(type))
    throw InputError(
        fmt::format("unknown object '{}' (catalogue {}: {})", type, scene.catalogue.path, scene.catalogue.names()));
  if (scene.objects[index].name == scene.objects[index].type) scene.objects[index].name = type;
  scene.objects[index].type = type;
}

void set_realism_profile(Scene& scene, RealismProfile profile) {
  scene.realism = make_error_model(profile, scene.realism_overrides);
}

void set_realism_profile(Scene& scene, const std::string& profile) {
  const std::optional<RealismProfile> p = parse_profile(profile);
  if (!p) throw InputError(fmt::format("--realism: expected 'ideal' or 'realistic', got '{}'", profile));
  set_realism_profile(scene, *p);
}

void set_object_at_initial_pose(Scene& scene, std::size_t index, const std::string& pose_name) {
  if (index >= scene.objects.size()) throw InputError(fmt::format("{}: no object #{} in the scene", scene.path, index));
  const NamedPose* p = scene.find_initial_pose(pose_name);
  if (!p) throw InputError(fmt::format("{}: no <InitialPose name=\"{}\">", scene.path, pose_name));
  auto& o = scene.objects[index];
  o.x_m = {p->pose.x_m, p->pose.x_m};
  o.y_m = {p->pose.y_m, p->pose.y_m};
  o.theta_rad = {p->pose.theta_rad, p->pose.theta_rad};
}

std::vector<PlacedObject> sample_objects(const Scene& scene, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto draw = [&rng](const Range& r) {
    // Always draw, so the stream does not depend on which ranges are fixed.
    const double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    return r.lo + (r.hi - r.lo) * u;
  };
  std::vector<PlacedObject> out;
  for (const auto& o : scene.objects) {
    PlacedObject p;
    p.name = o.name;
    p.spec = *scene.catalogue.find(o.type);
    p.pose = {draw(o.x_m), draw(o.y_m), draw(o.theta_rad)};
    p.spec.friction *= draw(scene.randomisation.friction_scale);
    p.spec.mass_kg *= draw(scene.randomisation.mass_scale);
    out.push_back(std::move(p));
  }
  return out;
}

std::string validate_file(const std::string& path) {
  tinyxml2::XMLDocument doc;
  load_xml(doc, path);
  const std::string root = doc.RootElement()->Name();
  if (root == "Objects") {
    const Catalogue c = load_catalogue(path);
    return fmt::format("{}: catalogue OK ({} objects: {})", path, c.objects.size(), c.names());
  }
  if (root == "Scene") {
    const Scene s = load_scene(path);
    return fmt::format("{}: scene '{}' OK ({} objects, {} walls)", path, s.name, s.objects.size(), s.walls.size());
  }
  throw InputError(fmt::format("{}:{}: root element <{}> is neither <Scene> nor <Objects>", path,
                               doc.RootElement()->GetLineNum(), root));
}

}  // namespace c2f::sim
