#include "app/trial_tree.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/node_factory.hpp"
#include "bt/load_error.hpp"
#include "db/db_error.hpp"
#include "db/queries.hpp"
#include "groot/btlog.hpp"
#include "groot/tree_xml.hpp"

namespace c2f::app {
namespace {

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return in ? text.str() : std::string();
}

}  // namespace

bt::Tree load_trial_tree(const db::TrialTree& source, const bt::Factory& factory) {
  const std::string what = fmt::format("trial {} (run {})", source.trial_id, source.run_id);
  if (source.tree_xml.empty()) throw db::DbError(what + ": the run recorded no tree XML");
  try {
    if (!source.tree_file.empty() && std::filesystem::is_regular_file(source.tree_file) &&
        file_text(source.tree_file) == source.tree_xml) {
      return factory.create_tree_from_file(source.tree_file);
    }
    return factory.create_tree_from_text(source.tree_xml, source.tree_file.empty() ? "<run tree>" : source.tree_file);
  } catch (const bt::LoadError& e) {
    throw db::DbError(fmt::format("{}: its tree does not load any more: {}", what, e.what()));
  }
}

void check_transitions_match(const bt::Tree& tree, const std::vector<db::TransitionRow>& transitions,
                             const std::string& what) {
  for (const db::TransitionRow& t : transitions) {
    const bt::TreeNode* node = t.uid >= 1 && t.uid <= tree.nodes().size() ? tree.nodes()[t.uid - 1u] : nullptr;
    if (node == nullptr || node->uid() != t.uid || node->path() != t.path) {
      throw db::DbError(
          fmt::format("{}: its transitions do not match the tree: uid {} is '{}' in the log but {} in "
                      "the tree (was the tree file changed after the run?)",
                      what, t.uid, t.path, node ? "'" + node->path() + "'" : std::string("no node")));
    }
  }
}

std::size_t export_trial_btlog(db::Database& database, std::int64_t trial_id, const std::string& output) {
  if (std::filesystem::path(output).extension() != ".btlog") {
    throw db::DbError(fmt::format("--btlog {}: the file name must end in .btlog (Groot2 opens only those)", output));
  }
  const db::TrialTree source = db::trial_tree(database, trial_id);
  const auto transitions = db::trial_transitions(database, trial_id);
  const auto factory = make_node_factory();
  const bt::Tree tree = load_trial_tree(source, *factory);
  check_transitions_match(tree, transitions, fmt::format("trial {}", trial_id));
  std::vector<groot::BtlogTransition> records;
  records.reserve(transitions.size());
  for (const db::TransitionRow& t : transitions) {
    const auto status = bt::parse_node_status(t.current);
    if (!status) {
      throw db::DbError(
          fmt::format("trial {}: transition of '{}' to unknown status '{}'", trial_id, t.path, t.current));
    }
    records.push_back({static_cast<std::uint64_t>(std::llround(std::max(0.0, t.time_s) * 1e6)), t.uid, *status});
  }
  try {
    groot::write_btlog(output, groot::groot_tree_xml(tree, *factory), source.started_at_us, records);
  } catch (const std::runtime_error& e) {
    throw db::DbError(e.what());
  }
  return records.size();
}

}  // namespace c2f::app
