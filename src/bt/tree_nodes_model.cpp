#include <tinyxml2.h>

#include "bt/factory.hpp"

namespace c2f::bt {

std::string tree_nodes_model_xml(const Factory& factory, bool include_builtins) {
  tinyxml2::XMLDocument doc;
  doc.InsertEndChild(doc.NewDeclaration());
  tinyxml2::XMLElement* root = doc.NewElement("root");
  root->SetAttribute("BTCPP_format", "4");
  doc.InsertEndChild(root);
  tinyxml2::XMLElement* models = doc.NewElement("TreeNodesModel");
  root->InsertEndChild(models);
  for (const auto& [id, m] : factory.manifests()) {
    if (m.builtin && !include_builtins) continue;
    if (m.kind == NodeKind::kSubTree) continue;
    tinyxml2::XMLElement* node = doc.NewElement(std::string(to_string(m.kind)).c_str());
    node->SetAttribute("ID", id.c_str());
    for (const auto& [port, info] : m.ports) {
      const char* tag = info.direction == PortDirection::kInput    ? "input_port"
                        : info.direction == PortDirection::kOutput ? "output_port"
                                                                   : "inout_port";
      tinyxml2::XMLElement* p = doc.NewElement(tag);
      p->SetAttribute("name", port.c_str());
      p->SetAttribute("type", info.type.name(factory.enums().get()).c_str());
      if (info.default_value) p->SetAttribute("default", info.default_value->c_str());
      if (!info.description.empty()) p->SetText(info.description.c_str());
      node->InsertEndChild(p);
    }
    if (!m.description.empty()) {
      tinyxml2::XMLElement* d = doc.NewElement("MetadataFields");
      tinyxml2::XMLElement* meta = doc.NewElement("Metadata");
      meta->SetAttribute("description", m.description.c_str());
      d->InsertEndChild(meta);
      node->InsertEndChild(d);
    }
    models->InsertEndChild(node);
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace c2f::bt
