#pragma once
// Instantiates the main tree of an XmlDocumentSet with a Factory's types (internal to c2f_bt).
#include <map>
#include <string>
#include <vector>

#include <tinyxml2.h>

#include "bt/factory.hpp"
#include "bt/tree.hpp"
#include "bt/xml_document.hpp"

namespace c2f::bt {

class TreeBuilder {
 public:
  /// More nodes than this (uids are 16-bit) is a load error, as is deeper nesting.
  static constexpr std::size_t kMaxNodes = 65535;
  static constexpr std::size_t kMaxDepth = 1000;

  TreeBuilder(const Factory& factory, const XmlDocumentSet& documents) : factory_(factory), documents_(documents) {}

  /// Throws LoadError.
  Tree build(Blackboard::Ptr root_blackboard, const std::string& source);

 private:
  struct Scope {
    Blackboard::Ptr blackboard;
    const XmlFile* file = nullptr;
    std::vector<std::string> subtree_stack;  ///< BehaviorTree IDs being instantiated
  };

  TreeNode* build_element(const tinyxml2::XMLElement* element, const Scope& scope, const std::string& path,
                          std::size_t depth);
  TreeNode* build_subtree(const tinyxml2::XMLElement* element, const std::string& subtree_id, const Scope& scope,
                          const std::string& path, std::size_t depth);
  /// The type ID an element stands for ("" plus `is_subtree` for SubTrees).
  std::string type_of(const tinyxml2::XMLElement* element, const Scope& scope, bool& is_subtree) const;
  /// Path component base of an element (before any "#k").
  std::string component_of(const tinyxml2::XMLElement* element, const Scope& scope) const;
  /// Full paths of an element's child elements, with "#k" where components repeat.
  std::vector<std::string> child_paths(const tinyxml2::XMLElement* element, const Scope& scope,
                                       const std::string& parent_path) const;
  void bind_ports(NodeConfig& config, const NodeManifest& manifest, const tinyxml2::XMLElement* element,
                  const Scope& scope, const std::string& node_label);
  void bind_conditions(NodeConfig& config, const tinyxml2::XMLElement* element, const Scope& scope,
                       const std::string& node_label);
  NodeConfig base_config(const tinyxml2::XMLElement* element, const Scope& scope, const std::string& type_id,
                         const std::string& path);
  TreeNode* add_node(std::unique_ptr<TreeNode> node);
  [[noreturn]] void fail(const Scope& scope, const tinyxml2::XMLElement* element, const std::string& message) const;

  /// Where a SubTree element wrote a literal into its subtree's blackboard, so that a port inside
  /// that cannot take the value is reported at the line the value was written on.
  struct LiteralOrigin {
    std::string file;
    int line = 0;
    std::string label;  ///< "SubTree 'S' port 'speed'"
  };

  const Factory& factory_;
  const XmlDocumentSet& documents_;
  std::map<const Blackboard::Entry*, LiteralOrigin> literal_origins_;
  Tree* tree_ = nullptr;
};

}  // namespace c2f::bt
