#pragma once
// Internal: the syntax tree built by the parser and walked by the evaluator.
#include <memory>
#include <string>
#include <vector>

#include "bt/script/value.hpp"

namespace c2f::bt::script {

enum class NodeKind { kLiteral, kName, kUnary, kBinary, kLogical, kCompare, kTernary, kAssign };

enum class Op {
  // unary
  kNegate,
  kNot,
  kComplement,
  // binary arithmetic / string
  kAdd,
  kSub,
  kMul,
  kDiv,
  kConcat,
  kBitAnd,
  kBitOr,
  kBitXor,
  // logical (short-circuit)
  kAnd,
  kOr,
  // comparison
  kEq,
  kNe,
  kLt,
  kLe,
  kGt,
  kGe,
  // assignment
  kCreate,
  kAssign,
  kAddAssign,
  kSubAssign,
  kMulAssign,
  kDivAssign,
};

/// The source spelling of an operator, for messages.
const char* op_text(Op op);

/// One syntax-tree node. `children` holds the operands in source order; a comparison chain
/// has n operands and n-1 entries in `chain`; an assignment's target is `name`. A name or an
/// assignment has `slot`: the index of `name` in Program::variables().
struct Node {
  NodeKind kind = NodeKind::kLiteral;
  Op op = Op::kAdd;
  int column = 0;
  int height = 1;  // 1 + the tallest child: bounds the evaluator's recursion
  Value literal;
  std::string name;
  std::size_t slot = 0;
  std::vector<Op> chain;
  std::vector<std::unique_ptr<Node>> children;
};

/// Parses a whole script into statements; throws ScriptError.
std::vector<std::unique_ptr<Node>> parse_statements(std::string_view code, int max_depth);

/// Evaluates one node against the environment into `out`; throws ScriptError.
class Environment;
void evaluate_node(const Node& node, Environment& env, Value& out);

}  // namespace c2f::bt::script
