#include "app/task_validation.hpp"

#include <fmt/format.h>
#include <tinyxml2.h>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <regex>
#include <set>

#include "app/node_factory.hpp"
#include "app/placement_checks.hpp"
#include "bt/load_error.hpp"
#include "geometry/units.hpp"
#include "nodes/pose_ports.hpp"

namespace c2f::app {
namespace {

using tinyxml2::XMLElement;

/// Input ports the skills read with try_get_input: unset means "not given", not a mistake.
const std::set<std::pair<std::string, std::string>> kOptionalInputs = {
    {"CoarseReach", "look_from"},     {"PushStage1", "object_pose"}, {"PushStage2", "object_pose"},
    {"PushStage2", "start_estimate"}, {"PushStage3", "object_pose"}, {"SingleStagePush", "object_pose"}};

/// Skill ports holding the object pose a push must reach.
bool is_target_port(const std::string& node, const std::string& port) {
  return port == "target" && (node == "InitialPushPose" || node.starts_with("PushStage") || node == "SingleStagePush");
}

std::optional<std::string> pointer_key(const std::string& text) {
  if (text.size() >= 3 && text.front() == '{' && text.back() == '}') return text.substr(1, text.size() - 2);
  return std::nullopt;
}

/// `<Type ID="..." name="...">` for messages.
std::string element_text(const XMLElement& e) {
  std::string text = fmt::format("<{}", e.Name());
  for (const char* a : {"ID", "name"}) {
    if (const char* v = e.Attribute(a)) text += fmt::format(" {}=\"{}\"", a, v);
  }
  return text + ">";
}

/// One blackboard scope: the root's or a SubTree instance's.
struct Scope {
  Scope* parent = nullptr;
  const XMLElement* subtree = nullptr;       ///< the SubTree element that made it (null: root)
  std::map<std::string, std::string> remap;  ///< local port -> key in the parent scope
  std::set<std::string> set_keys;
  std::map<std::string, std::string> values;  ///< literal values known before the run
  bool autoremap = false;
};

/// Where a key lives: its scope, its name there, and the SubTree element that last mapped it.
struct Resolved {
  Scope* scope;
  std::string key;
  const XMLElement* mapped_by = nullptr;
  std::string mapped_port;
};

Resolved resolve(Scope& s, const std::string& key) {
  if (auto it = s.remap.find(key); it != s.remap.end() && s.parent) {
    Resolved r = resolve(*s.parent, it->second);
    if (r.mapped_by == nullptr) r.mapped_by = s.subtree, r.mapped_port = key;
    return r;
  }
  if (s.autoremap && s.parent && !s.set_keys.count(key)) {
    Resolved r = resolve(*s.parent, key);
    if (r.scope->set_keys.count(r.key)) return r;
  }
  return {&s, key, nullptr, {}};
}

class Walker {
 public:
  Walker(const bt::Factory& factory, const std::string& file, const tinyxml2::XMLDocument& doc, const sim::Scene* scene)
      : factory_(factory), file_(file), doc_(doc), scene_(scene) {}

  std::vector<TaskProblem> problems;

  void walk_tree(const std::string& id, Scope& scope, int depth) {
    const XMLElement* tree = find_tree(id);
    if (tree == nullptr || depth > 32) return;  // the loader has already rejected these
    for (const XMLElement* c = tree->FirstChildElement(); c; c = c->NextSiblingElement()) walk(*c, scope, depth);
  }

 private:
  const XMLElement* find_tree(const std::string& id) const {
    for (const XMLElement* t = doc_.RootElement()->FirstChildElement("BehaviorTree"); t;
         t = t->NextSiblingElement("BehaviorTree")) {
      if (const char* a = t->Attribute("ID"); a && id == a) return t;
    }
    return nullptr;
  }

  std::string where(const XMLElement& e) const { return fmt::format("{}:{}", file_, e.GetLineNum()); }

  void set_scripted_keys(const XMLElement& e, Scope& scope) {
    static const std::regex assignment(R"(([A-Za-z_@][A-Za-z0-9_]*)\s*:=)");
    for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
      const std::string name = a->Name();
      if (name != "code" && !name.starts_with("_on") && name != "_post") continue;
      const std::string code = a->Value();
      for (std::sregex_iterator it(code.begin(), code.end(), assignment), end; it != end; ++it) {
        std::string key = (*it)[1];
        if (key.starts_with("@")) key.erase(0, 1);
        Resolved r = key.size() == std::string((*it)[1]).size() ? resolve(scope, key) : resolve(root(scope), key);
        r.scope->set_keys.insert(r.key);
      }
    }
  }

  static Scope& root(Scope& s) { return s.parent ? root(*s.parent) : s; }

  void report_unset(const XMLElement& e, const std::string& node, const std::string& port, const std::string& key,
                    Scope& scope) {
    const Resolved r = resolve(scope, key);
    if (!reported_.insert({r.mapped_by != nullptr ? r.mapped_by : &e, r.key}).second) return;
    if (r.mapped_by != nullptr) {
      problems.push_back(
          {where(*r.mapped_by), element_text(*r.mapped_by), r.mapped_port, "",
           fmt::format("{}=\"{{{}}}\": the blackboard key '{}' is never set (read by <{}> {} at line {})",
                       r.mapped_port, r.key, r.key, node, port, e.GetLineNum()),
           fmt::format("set '{}' in the scene (<Entry key=\"{}\" value=\"...\"/> in <Blackboard>, or a "
                       "<Target name=\"{}\">), with --set {}=..., or write the value in {}=\"...\"",
                       r.key, r.key, r.key, r.key, r.mapped_port)});
    } else if (scope.parent != nullptr && r.scope == &scope) {
      problems.push_back(
          {where(e), element_text(e), port, "",
           fmt::format("{}=\"{{{}}}\": the key '{}' is local to the subtree and set by no node before it", port, key,
                       key),
           fmt::format("map it on {} at line {}: {}=\"{{outer_key}}\" or {}=\"value\"", element_text(*scope.subtree),
                       scope.subtree->GetLineNum(), key, key)});
    } else {
      problems.push_back({where(e), element_text(e), port, "",
                          fmt::format("{}=\"{{{}}}\": the blackboard key '{}' is set by neither the scene, --set, nor "
                                      "an earlier node",
                                      port, r.key, r.key),
                          fmt::format("add <Entry key=\"{}\" value=\"...\"/> to the scene's <Blackboard> (or a <Target "
                                      "name=\"{}\">), or run with --set {}=...",
                                      r.key, r.key, r.key)});
    }
  }

  /// The text a key holds before the run, if known.
  std::optional<std::string> value_of(Scope& scope, const std::string& key) {
    const Resolved r = resolve(scope, key);
    if (auto it = r.scope->values.find(r.key); it != r.scope->values.end()) return it->second;
    return std::nullopt;
  }

  /// Which scene object a CoarseReach means: its near (or look_from) position.
  void note_coarse_reach(const XMLElement& e, Scope& scope) {
    last_object_.reset();
    if (scene_ == nullptr) return;
    auto text_of = [&](const char* port) -> std::optional<std::string> {
      const char* a = e.Attribute(port);
      if (a == nullptr) return port == std::string("look_from") ? value_of(scope, "look_from") : std::nullopt;
      if (auto key = pointer_key(a)) return value_of(scope, *key);
      return std::string(a);
    };
    try {
      if (auto near = text_of("near"); near && !near->empty()) {
        const auto semi = near->find(';');
        const Eigen::Vector2d p{geometry::mm_to_m(std::stod(near->substr(0, semi))),
                                geometry::mm_to_m(std::stod(near->substr(semi + 1)))};
        const char* r = e.Attribute("near_radius_mm");
        last_object_ = object_near(*scene_, p, geometry::mm_to_m(r ? std::stod(r) : 60.0));
      } else if (auto look = text_of("look_from")) {
        const geometry::Pose4 l = bt::StringConverter<geometry::Pose4>::parse(*look);
        last_object_ = object_near(*scene_, {l.x_m, l.y_m}, 0.12);
      }
    } catch (const std::exception&) {
      // A malformed value fails the skill at its start, with the port named.
    }
    if (!last_object_ && scene_->objects.size() == 1) last_object_ = 0;
  }

  void check_target(const XMLElement& e, const std::string& port, const std::string& text, Scope& scope) {
    if (scene_ == nullptr) return;
    std::optional<std::string> value = text;
    std::string source;
    if (auto key = pointer_key(text)) {
      value = value_of(scope, *key);
      source = fmt::format(" (blackboard key '{}')", resolve(scope, *key).key);
    }
    if (!value) return;  // set by a node during the run
    geometry::Pose2 target;
    try {
      target = bt::StringConverter<geometry::Pose2>::parse(*value);
    } catch (const std::exception&) {
      return;  // a malformed literal is the loader's; a malformed entry fails at its first use
    }
    std::optional<std::size_t> object = last_object_;
    if (!object && scene_->objects.size() == 1) object = 0;
    if (!checked_targets_.insert({*value, object.value_or(SIZE_MAX)}).second) return;
    for (const PlacementProblem& p : app::check_target(*scene_, target, object)) {
      problems.push_back(
          {where(e), element_text(e), port, object ? scene_->objects[*object].name : "", p.message + source, p.fix});
    }
  }

  void walk_subtree(const XMLElement& e, Scope& scope, int depth) {
    const char* id = e.Attribute("ID");
    if (id == nullptr) return;
    auto child = std::make_unique<Scope>();
    child->parent = &scope;
    child->subtree = &e;
    child->autoremap = e.BoolAttribute("_autoremap", false);
    for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
      const std::string name = a->Name();
      if (name == "ID" || name == "name" || name.starts_with("_")) continue;
      const std::string text = a->Value();
      if (auto key = pointer_key(text)) {
        child->remap[name] = *key == "=" ? name : *key;
      } else {
        child->set_keys.insert(name);
        child->values[name] = text;
      }
    }
    walk_tree(id, *child, depth + 1);
    scopes_.push_back(std::move(child));
  }

  void walk(const XMLElement& e, Scope& scope, int depth) {
    const std::string tag = e.Name();
    if (tag == "SubTree") return walk_subtree(e, scope, depth);
    const std::string node =
        (tag == "Action" || tag == "Condition" || tag == "Control" || tag == "Decorator") && e.Attribute("ID")
            ? e.Attribute("ID")
            : tag;
    if (node == "CoarseReach") note_coarse_reach(e, scope);
    std::vector<std::string> outputs;
    if (const bt::NodeManifest* m = factory_.manifest(node)) {
      for (const auto& [port, info] : m->ports) {
        const char* attr = e.Attribute(port.c_str());
        const std::optional<std::string> text = attr ? std::optional<std::string>(attr) : info.default_value;
        if (!text) continue;
        const auto key = pointer_key(*text);
        if (info.direction != bt::PortDirection::kOutput) {
          if (is_target_port(node, port)) check_target(e, port, *text, scope);
          if (key && attr != nullptr) {
            // Ports the XML writes are checked (a default "{key}" may be read with try_get_input).
            // An optional port may be left unset, but not mapped by a SubTree to a key nobody sets.
            const Resolved r = resolve(scope, *key);
            const bool optional = kOptionalInputs.count({node, port}) && r.mapped_by == nullptr;
            if (!optional && !r.scope->set_keys.count(r.key)) report_unset(e, node, port, *key, scope);
          }
        }
        if (key && info.direction != bt::PortDirection::kInput) outputs.push_back(*key);
      }
    }
    for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) walk(*c, scope, depth);
    for (const std::string& key : outputs) {
      Resolved r = resolve(scope, key);
      r.scope->set_keys.insert(r.key);
      r.scope->values.erase(r.key);  // overwritten during the run
    }
    set_scripted_keys(e, scope);
  }

  const bt::Factory& factory_;
  std::string file_;
  const tinyxml2::XMLDocument& doc_;
  const sim::Scene* scene_;
  std::vector<std::unique_ptr<Scope>> scopes_;
  std::optional<std::size_t> last_object_;
  std::set<std::pair<std::string, std::size_t>> checked_targets_;
  std::set<std::pair<const XMLElement*, std::string>> reported_;
};

std::string main_tree_id(const tinyxml2::XMLDocument& doc) {
  const XMLElement* root = doc.RootElement();
  if (const char* m = root->Attribute("main_tree_to_execute")) return m;
  const XMLElement* t = root->FirstChildElement("BehaviorTree");
  return t && t->Attribute("ID") ? t->Attribute("ID") : "";
}

}  // namespace

std::string TaskProblem::to_string() const {
  return fmt::format("{}: {}{}: {}{}; fix: {}", where, element, attribute.empty() ? "" : " " + attribute,
                     object.empty() ? "" : "object '" + object + "' ", message, fix);
}

std::vector<std::pair<std::string, std::string>> initial_blackboard(
    const sim::Scene* scene, const std::vector<std::pair<std::string, std::string>>& sets) {
  std::vector<std::pair<std::string, std::string>> entries;
  if (scene != nullptr) {
    for (const sim::NamedPose& t : scene->targets) {
      entries.emplace_back(t.name, bt::StringConverter<geometry::Pose2>::to_string(t.pose));
    }
    entries.insert(entries.end(), scene->blackboard.begin(), scene->blackboard.end());
  }
  entries.insert(entries.end(), sets.begin(), sets.end());
  return entries;
}

std::vector<TaskProblem> validate_task(const bt::Factory& factory, const std::string& tree_file,
                                       const sim::Scene* scene,
                                       const std::vector<std::pair<std::string, std::string>>& sets) {
  std::vector<TaskProblem> problems;
  if (scene != nullptr) {
    for (const PlacementProblem& p : check_objects(*scene)) {
      const sim::SceneObject& o = scene->objects[*p.object];
      problems.push_back(
          {o.defined_at, fmt::format("<Object type=\"{}\">", o.type), p.attribute, o.name, p.message, p.fix});
    }
  }
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(tree_file.c_str()) != tinyxml2::XML_SUCCESS || doc.RootElement() == nullptr) return problems;
  Scope root;
  for (const auto& [key, value] : initial_blackboard(scene, sets)) {
    root.set_keys.insert(key);
    root.values[key] = value;
  }
  Walker walker(factory, tree_file, doc, scene);
  walker.walk_tree(main_tree_id(doc), root, 0);
  problems.insert(problems.end(), walker.problems.begin(), walker.problems.end());
  return problems;
}

std::vector<std::string> task_problem_lines(const std::string& tree_file, const sim::Scene* scene,
                                            const std::vector<std::pair<std::string, std::string>>& sets) {
  const auto factory = make_node_factory();
  try {
    factory->create_tree_from_file(tree_file);
  } catch (const bt::LoadError& e) {
    return {e.what()};
  }
  std::vector<std::string> lines;
  for (const TaskProblem& p : validate_task(*factory, tree_file, scene, sets)) lines.push_back(p.to_string());
  return lines;
}

std::vector<std::string> robot_skills_used(const bt::Factory& factory, const std::string& tree_file) {
  const bt::Factory builtins;
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(tree_file.c_str()) != tinyxml2::XML_SUCCESS || doc.RootElement() == nullptr) return {};
  std::set<std::string> used;
  std::vector<const XMLElement*> stack{doc.RootElement()};
  while (!stack.empty()) {
    const XMLElement* e = stack.back();
    stack.pop_back();
    const std::string name = e->Name();
    if (factory.manifest(name) != nullptr && builtins.manifest(name) == nullptr) used.insert(name);
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) stack.push_back(c);
  }
  return {used.begin(), used.end()};
}

}  // namespace c2f::app
