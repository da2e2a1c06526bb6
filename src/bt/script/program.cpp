#include "bt/script/program.hpp"

#include "bt/script/ast.hpp"

namespace c2f::bt::script {

Program Program::compile(std::string_view code) {
  Program program;
  program.code_ = std::string(code);
  for (auto& statement : parse_statements(code, kMaxDepth)) {
    program.statements_.push_back(std::shared_ptr<const Node>(std::move(statement)));
  }
  return program;
}

Value Program::evaluate(Environment& env) const {
  Value last;
  for (const auto& statement : statements_) last = evaluate_node(*statement, env);
  return last;
}

}  // namespace c2f::bt::script
