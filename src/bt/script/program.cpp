#include "bt/script/program.hpp"

#include "bt/script/ast.hpp"

#include <algorithm>

namespace c2f::bt::script {
namespace {

// Numbers every name and assignment target by its index in `variables` (added when new).
// Recursion is bounded by the parser's depth limit.
void number_variables(Node& node, std::vector<std::string>& variables) {
  if (node.kind == NodeKind::kName || node.kind == NodeKind::kAssign) {
    const auto it = std::find(variables.begin(), variables.end(), node.name);
    node.slot = static_cast<std::size_t>(it - variables.begin());
    if (it == variables.end()) variables.push_back(node.name);
  }
  for (const auto& child : node.children) number_variables(*child, variables);
}

}  // namespace

Program Program::compile(std::string_view code) {
  Program program;
  program.code_ = std::string(code);
  for (auto& statement : parse_statements(code, kMaxDepth)) {
    number_variables(*statement, program.variables_);
    program.statements_.push_back(std::shared_ptr<const Node>(std::move(statement)));
  }
  return program;
}

Value Program::evaluate(Environment& env) const {
  Value last;
  for (const auto& statement : statements_) evaluate_node(*statement, env, last);
  return last;
}

}  // namespace c2f::bt::script
