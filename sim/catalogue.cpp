#include "sim/catalogue.hpp"

#include <fmt/format.h>
#include <tinyxml2.h>

#include <cmath>

#include "geometry/units.hpp"
#include "sim/xml_fields.hpp"

namespace c2f::sim {

using geometry::kPi;
using geometry::mm_to_m;

const char* shape_name(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::kBox: return "box";
    case ShapeKind::kRegularPrism: return "regular_prism";
    case ShapeKind::kPolygonPrism: return "polygon_prism";
    case ShapeKind::kCylinder: return "cylinder";
    case ShapeKind::kSphere: return "sphere";
  }
  return "?";
}

double ObjectSpec::bounding_radius_m() const {
  if (!is_prism()) return radius_m;
  double r = 0;
  for (const auto& v : footprint_m) r = std::max(r, v.norm());
  return r;
}

geometry::SymmetryPeriod ObjectSpec::symmetry() const {
  switch (shape) {
    case ShapeKind::kBox: return std::abs(size_x_m - size_y_m) < 1e-9 ? kPi / 2 : kPi;
    case ShapeKind::kRegularPrism: return 2 * kPi / sides;
    case ShapeKind::kPolygonPrism: return 2 * kPi;
    default: return std::nullopt;
  }
}

const ObjectSpec* Catalogue::find(const std::string& name) const {
  for (const auto& o : objects)
    if (o.name == name) return &o;
  return nullptr;
}

std::string Catalogue::names() const {
  std::string s;
  for (const auto& o : objects) s += (s.empty() ? "" : ", ") + o.name;
  return s;
}

namespace {

Colour parse_colour(const XmlSource& src, const tinyxml2::XMLElement& e) {
  auto text = text_attr(e, "colour");
  if (!text) return {};
  unsigned r = 0, g = 0, b = 0;
  char tail = 0;
  if (text->size() != 7 || std::sscanf(text->c_str(), "#%2x%2x%2x%c", &r, &g, &b, &tail) != 3)
    src.fail(e, "colour", fmt::format("expected '#rrggbb', got '{}'", *text));
  return {double(b), double(g), double(r)};
}

double positive_mm(const XmlSource& src, const tinyxml2::XMLElement& e, const char* name) {
  const double v = number_attr(src, e, name);
  if (v <= 0) src.fail(e, name, fmt::format("must be > 0, got {}", v));
  return mm_to_m(v);
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

std::vector<Eigen::Vector2d> parse_vertices(const XmlSource& src, const tinyxml2::XMLElement& e) {
  const std::string text = required_text(src, e, "vertices_mm");
  std::vector<Eigen::Vector2d> pts;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t semi = text.find(';', start);
    const std::string item = text.substr(start, semi == std::string::npos ? std::string::npos : semi - start);
    const std::size_t comma = item.find(',');
    std::optional<double> x, y;
    if (comma != std::string::npos) {
      x = parse_number(item.substr(0, comma));
      y = parse_number(item.substr(comma + 1));
    }
    if (!x || !y) src.fail(e, "vertices_mm", fmt::format("expected 'x,y;x,y;...', bad vertex '{}'", item));
    pts.emplace_back(mm_to_m(*x), mm_to_m(*y));
    if (semi == std::string::npos) break;
    start = semi + 1;
  }
  if (pts.size() < 3) src.fail(e, "vertices_mm", "needs at least 3 vertices");
  double area2 = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) area2 += cross(pts[i], pts[(i + 1) % pts.size()]);
  if (std::abs(area2) < 1e-10) src.fail(e, "vertices_mm", "polygon has no area");
  if (area2 < 0) std::reverse(pts.begin(), pts.end());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& a = pts[i];
    const auto& b = pts[(i + 1) % pts.size()];
    const auto& c = pts[(i + 2) % pts.size()];
    if (cross(b - a, c - b) <= 0) src.fail(e, "vertices_mm", "polygon is not strictly convex");
  }
  // Re-centre on the area centroid so the body frame sits at the footprint's centre.
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  double area = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& a = pts[i];
    const auto& b = pts[(i + 1) % pts.size()];
    const double w = cross(a, b);
    area += w;
    centroid += (a + b) * w;
  }
  centroid /= (3 * area);
  for (auto& p : pts) p -= centroid;
  return pts;
}

ObjectSpec parse_object(const XmlSource& src, const tinyxml2::XMLElement& e) {
  ObjectSpec o;
  o.defined_at = src.where(e);
  o.name = required_text(src, e, "name");
  const std::string shape = required_text(src, e, "shape");
  std::vector<std::string> allowed{"name", "shape", "mass_kg", "friction", "colour", "rolling_mm", "material"};
  if (shape == "box") {
    o.shape = ShapeKind::kBox;
    o.size_x_m = positive_mm(src, e, "size_x_mm");
    o.size_y_m = positive_mm(src, e, "size_y_mm");
    o.height_m = positive_mm(src, e, "height_mm");
    const double hx = o.size_x_m / 2, hy = o.size_y_m / 2;
    o.footprint_m = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
    allowed.insert(allowed.end(), {"size_x_mm", "size_y_mm", "height_mm"});
  } else if (shape == "regular_prism") {
    o.shape = ShapeKind::kRegularPrism;
    o.sides = int_attr(src, e, "sides");
    if (o.sides < 3 || o.sides > 64) src.fail(e, "sides", fmt::format("must be 3..64, got {}", o.sides));
    o.radius_m = positive_mm(src, e, "radius_mm");
    o.height_m = positive_mm(src, e, "height_mm");
    // A flat face toward +x: vertices at angles pi/N + 2 pi k / N.
    for (int k = 0; k < o.sides; ++k) {
      const double a = kPi / o.sides + 2 * kPi * k / o.sides;
      o.footprint_m.emplace_back(o.radius_m * std::cos(a), o.radius_m * std::sin(a));
    }
    allowed.insert(allowed.end(), {"sides", "radius_mm", "height_mm"});
  } else if (shape == "polygon_prism") {
    o.shape = ShapeKind::kPolygonPrism;
    o.footprint_m = parse_vertices(src, e);
    o.height_m = positive_mm(src, e, "height_mm");
    allowed.insert(allowed.end(), {"vertices_mm", "height_mm"});
  } else if (shape == "cylinder") {
    o.shape = ShapeKind::kCylinder;
    o.radius_m = positive_mm(src, e, "radius_mm");
    o.height_m = positive_mm(src, e, "height_mm");
    allowed.insert(allowed.end(), {"radius_mm", "height_mm"});
  } else if (shape == "sphere") {
    o.shape = ShapeKind::kSphere;
    o.radius_m = positive_mm(src, e, "radius_mm");
    o.height_m = 2 * o.radius_m;
    allowed.insert(allowed.end(), {"radius_mm"});
  } else {
    src.fail(e, "shape",
             fmt::format("unknown shape '{}' (known: box, regular_prism, polygon_prism, cylinder, sphere)", shape));
  }
  check_attributes(src, e, allowed);
  o.mass_kg = number_attr(src, e, "mass_kg");
  if (o.mass_kg <= 0 || o.mass_kg > 100)
    src.fail(e, "mass_kg", fmt::format("must be in (0, 100] kg, got {}", o.mass_kg));
  o.friction = number_attr(src, e, "friction", 0.5);
  if (o.friction < 0 || o.friction > 5) src.fail(e, "friction", fmt::format("must be in [0, 5], got {}", o.friction));
  o.colour = parse_colour(src, e);
  o.rolling_resistance_m = mm_to_m(number_attr(src, e, "rolling_mm", 0));
  if (auto material = text_attr(e, "material")) {
    if (*material != "opaque" && *material != "glass")
      src.fail(e, "material", fmt::format("expected 'opaque' or 'glass', got '{}'", *material));
    o.glass = *material == "glass";
  }
  if (o.rolling_resistance_m < 0 || o.rolling_resistance_m > o.bounding_radius_m())
    src.fail(e, "rolling_mm", "must be between 0 and the object's radius");
  if (o.bounding_radius_m() > 0.5 || o.height_m > 0.5)
    src.fail(e, "", "object larger than 1 m across or 0.5 m tall: check the units (mm)");
  return o;
}

}  // namespace

Catalogue load_catalogue(const std::string& path) {
  tinyxml2::XMLDocument doc;
  load_xml(doc, path);
  const XmlSource src{path};
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (std::string(root->Name()) != "Objects") src.fail(*root, "", "expected root element <Objects>");
  Catalogue cat;
  cat.path = path;
  for (const auto* e = root->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    if (std::string(e->Name()) != "Object") src.fail(*e, "", "expected <Object>");
    ObjectSpec o = parse_object(src, *e);
    if (const ObjectSpec* dup = cat.find(o.name))
      src.fail(*e, "name", fmt::format("duplicate object '{}' (first defined at {})", o.name, dup->defined_at));
    cat.objects.push_back(std::move(o));
  }
  if (cat.objects.empty()) src.fail(*root, "", "catalogue has no objects");
  return cat;
}

}  // namespace c2f::sim
