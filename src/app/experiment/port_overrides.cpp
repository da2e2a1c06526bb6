#include "app/experiment/port_overrides.hpp"

#include <fmt/format.h>
#include <tinyxml2.h>

#include <stdexcept>

namespace c2f::app::experiment {
namespace {

/// The node type an element stands for: its ID attribute for the explicit form, else its name.
std::string node_type(const tinyxml2::XMLElement& e) {
  const std::string name = e.Name();
  if (name == "Action" || name == "Condition" || name == "Control" || name == "Decorator" || name == "SubTree") {
    const char* id = e.Attribute("ID");
    return id != nullptr ? id : name;
  }
  return name;
}

void visit(tinyxml2::XMLElement& e, const bt::Factory& factory, const std::vector<PortOverride>& overrides,
           std::vector<int>& applied) {
  if (const bt::NodeManifest* manifest = factory.manifest(node_type(e))) {
    for (std::size_t i = 0; i < overrides.size(); ++i) {
      const PortOverride& o = overrides[i];
      if (!manifest->ports.contains(o.port) || e.Attribute(o.port.c_str()) != nullptr) continue;
      e.SetAttribute(o.port.c_str(), o.value.c_str());
      ++applied[i];
    }
  }
  for (tinyxml2::XMLElement* child = e.FirstChildElement(); child != nullptr; child = child->NextSiblingElement()) {
    visit(*child, factory, overrides, applied);
  }
}

}  // namespace

OverriddenTree apply_port_overrides(const std::string& xml, const std::string& source_name, const bt::Factory& factory,
                                    const std::vector<PortOverride>& overrides) {
  OverriddenTree out;
  out.applied.assign(overrides.size(), 0);
  if (overrides.empty()) {
    out.xml = xml;
    return out;
  }
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error(fmt::format("{}:{}: malformed XML: {}", source_name, doc.ErrorLineNum(), doc.ErrorStr()));
  }
  tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr) throw std::runtime_error(fmt::format("{}: no root element", source_name));
  for (tinyxml2::XMLElement* tree = root->FirstChildElement("BehaviorTree"); tree != nullptr;
       tree = tree->NextSiblingElement("BehaviorTree")) {
    for (tinyxml2::XMLElement* child = tree->FirstChildElement(); child != nullptr;
         child = child->NextSiblingElement()) {
      visit(*child, factory, overrides, out.applied);
    }
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  out.xml = printer.CStr();
  return out;
}

}  // namespace c2f::app::experiment
