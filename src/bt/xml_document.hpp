#pragma once
// The XML side of loading (internal to c2f_bt): files, includes, BehaviorTree definitions and
// SubTree port models, before any node is built.
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <tinyxml2.h>

#include "bt/ports.hpp"

namespace c2f::bt {

struct XmlFile {
  std::string display_name;         ///< as given (for messages)
  std::filesystem::path directory;  ///< includes resolve against it
  tinyxml2::XMLDocument document;
};

struct TreeDefinition {
  std::string id;
  const tinyxml2::XMLElement* element = nullptr;
  const XmlFile* file = nullptr;
};

/// Ports a <TreeNodesModel><SubTree ID> declares (their defaults fill unset remappings).
struct SubTreeModel {
  PortsList ports;
};

/// tinyxml2's error of `document` in words ("element <Sequence> is not closed, or its content
/// is malformed"), without tinyxml2's "Error=XML_ERROR_... ErrorID=..." prefix or the line.
std::string describe_xml_error(const tinyxml2::XMLDocument& document);

/// Every file of one load. Throws LoadError for malformed XML, an empty file, a wrong root
/// element or format, an unreadable or cyclic include, a duplicate BehaviorTree ID, and
/// unexpected elements under <root>.
class XmlDocumentSet {
 public:
  void load_file(const std::filesystem::path& path);
  void load_text(std::string_view xml, const std::string& source_name, const std::filesystem::path& directory);

  const std::map<std::string, TreeDefinition, std::less<>>& trees() const { return trees_; }
  const std::map<std::string, SubTreeModel, std::less<>>& subtree_models() const { return subtree_models_; }
  /// main_tree_to_execute of the first (top) file; "" when absent.
  const std::string& main_tree_id() const { return main_tree_id_; }
  /// The top file and the line of its <root> element.
  const XmlFile& top_file() const { return *files_.front(); }
  int root_line() const { return root_line_; }

 private:
  void parse(std::unique_ptr<XmlFile> file, std::string_view text, const std::string& include_line_file,
             int include_line);
  void load_include(const XmlFile& from, const tinyxml2::XMLElement* include);
  void read_models(const XmlFile& file, const tinyxml2::XMLElement* models);

  std::vector<std::unique_ptr<XmlFile>> files_;
  std::set<std::filesystem::path> loaded_;    ///< canonical paths already parsed
  std::vector<std::filesystem::path> stack_;  ///< canonical paths being parsed (cycle check)
  std::map<std::string, TreeDefinition, std::less<>> trees_;
  std::map<std::string, SubTreeModel, std::less<>> subtree_models_;
  std::string main_tree_id_;
  int root_line_ = 0;
};

}  // namespace c2f::bt
