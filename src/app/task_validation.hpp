#pragma once
// Checks of a task (a behaviour tree with its scene and --set entries) before anything moves,
// as `c2f validate TREE --scene SCENE` and `c2f run` do:
//   - every blackboard key an input port reads is set by the scene (<Blackboard> entries and
//     <Target name> poses), a --set entry, or an earlier node's output port or Script (document
//     order, following SubTree remapping: a missing key is named as the outer key the SubTree
//     element maps, at that element's line);
//   - each object of the scene lies on the table, inside the arm's reach, apart from the others
//     and the walls (its whole randomisation range);
//   - each push target, and the push poses it implies for its object, is reachable (the 170 mm
//     inner reach, the 440 mm outer one, the table).
// Pure: reads files, returns problems; the caller prints them and exits 2.
#include <string>
#include <utility>
#include <vector>

#include "bt/factory.hpp"
#include "sim/scene.hpp"

namespace c2f::app {

/// One problem: where (file:line), the element and attribute, the object concerned (may be
/// empty), what is wrong and how to fix it.
struct TaskProblem {
  std::string where;      ///< "trees/x.xml:12"
  std::string element;    ///< "<SubTree ID=\"PackObject\" name=\"PackCan\">"
  std::string attribute;  ///< "look_from" (may be empty)
  std::string object;     ///< the scene object's name (may be empty)
  std::string message;
  std::string fix;
  /// "where: element attribute: [object: ]message; fix: fix" on one line.
  std::string to_string() const;
};

/// The keys the root blackboard starts with: the scene's <Target name> poses, its <Blackboard>
/// entries (which override a target of the same name) and `sets` (which override both), in the
/// order they are written. `scene` may be null.
std::vector<std::pair<std::string, std::string>> initial_blackboard(
    const sim::Scene* scene, const std::vector<std::pair<std::string, std::string>>& sets);

/// Every problem of `tree_file` (which must already load with `factory`: call it after
/// create_tree_from_file) with `scene` (null: only the blackboard keys, from `sets`).
std::vector<TaskProblem> validate_task(const bt::Factory& factory, const std::string& tree_file,
                                       const sim::Scene* scene,
                                       const std::vector<std::pair<std::string, std::string>>& sets);

/// The whole pre-run check as `c2f validate --scene` and `c2f run` print it: the tree's load
/// errors (as `c2f validate TREE` gives them), else validate_task's problems, one line each;
/// empty when the task may run.
std::vector<std::string> task_problem_lines(const std::string& tree_file, const sim::Scene* scene,
                                            const std::vector<std::pair<std::string, std::string>>& sets);

/// The robot skills (node types `factory` has beyond the engine's built-ins) that `tree_file`
/// uses, sorted, without duplicates; empty for a tree of built-ins and Scripted only.
std::vector<std::string> robot_skills_used(const bt::Factory& factory, const std::string& tree_file);

}  // namespace c2f::app
