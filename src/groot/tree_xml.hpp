#pragma once
// A loaded tree as the XML Groot2 reads from a running executor or a .btlog file (what
// BT.CPP's WriteTreeToXML(tree, add_metadata = true, add_builtin_models = true) writes):
//
//   <root BTCPP_format="4">
//     <BehaviorTree ID="Main" _fullpath="">            the main tree
//       <Sequence name="task" _uid="1"> ...            every node: its type, name, _uid, ports
//         <SubTree ID="Push" _fullpath="Main/task/Push" _uid="4"/>   no children here:
//     <BehaviorTree ID="Push" _fullpath="Main/task/Push">            each SubTree instance has
//       <Scripted name="Scripted" _uid="5" .../>                     its own BehaviorTree
//     <TreeNodesModel> the models of every node type the tree uses </TreeNodesModel>
//   </root>
//
// Uids are the engine's (TreeNode::uid); a SubTree instance's `_fullpath` is its SubTree
// node's full path (TreeNode::path), which also names its blackboard in blackboard requests.
#include <string>
#include <vector>

#include "bt/factory.hpp"
#include "bt/tree.hpp"

namespace c2f::groot {

/// `factory` is the one that built `tree` (for the node models).
std::string groot_tree_xml(const bt::Tree& tree, const bt::Factory& factory);

/// A SubTree instance, or the main tree (`node` = nullptr, `path` = "", `id` = the main tree's ID).
struct TreeInstance {
  std::string id;
  std::string path;
  const bt::TreeNode* node = nullptr;  ///< the SubTree node
  const bt::TreeNode* root = nullptr;  ///< the instance's root node
};

/// The main tree first, then every SubTree instance in uid order.
std::vector<TreeInstance> tree_instances(const bt::Tree& tree);

}  // namespace c2f::groot
