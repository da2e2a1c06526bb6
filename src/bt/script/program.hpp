#pragma once
// A compiled script: statements separated by ';' (BehaviorTree.CPP 4.x scripting syntax).
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "bt/script/environment.hpp"
#include "bt/script/script_error.hpp"
#include "bt/script/value.hpp"

namespace c2f::bt::script {

struct Node;

/// Immutable, cheap to copy (the syntax tree is shared), safe to evaluate from several nodes.
///
/// Grammar, loosest binding first (see docs/tree-format.md for the user-level summary):
///   statements  := expr (';' expr)* [';']
///   expr        := ternary [ (':=' | '=' | '+=' | '-=' | '*=' | '/=') ternary ]   lhs must be a name
///   ternary     := logical [ '?' expr ':' ternary ]
///   logical     := compare (('&&' | '||') compare)*      one level, left to right, as BT.CPP
///   compare     := bitwise (('==' | '!=' | '<' | '<=' | '>' | '>=') bitwise)*   chained: a<b<c
///   bitwise     := concat (('&' | '|' | '^') concat)*
///   concat      := sum ('..' sum)*
///   sum         := product (('+' | '-') product)*
///   product     := unary (('*' | '/') unary)*
///   unary       := ('-' | '!' | '~') unary | primary
///   primary     := integer | hex | real | 'string' | "string" | true | false | name | '(' expr ')'
/// Names are [A-Za-z_@][A-Za-z0-9_]*; an enumerator known to the Environment wins over a variable.
/// Nesting deeper than kMaxDepth is a ScriptError, so no input can overflow the stack.
class Program {
 public:
  static constexpr int kMaxDepth = 200;

  /// An empty program; evaluating it returns an empty Value.
  Program() = default;
  /// Throws ScriptError (with column) on a syntax error or an empty script.
  static Program compile(std::string_view code);
  /// Runs every statement in order; returns the value of the last one.
  Value evaluate(Environment& env) const;

  bool empty() const { return statements_.empty(); }
  const std::string& code() const { return code_; }
  /// The distinct variable names the script reads or writes (enumerator names included), in
  /// order of first appearance. A name's index here is the `slot` the evaluator passes to the
  /// Environment's slot functions.
  const std::vector<std::string>& variables() const { return variables_; }

 private:
  std::string code_;
  std::vector<std::shared_ptr<const Node>> statements_;
  std::vector<std::string> variables_;
};

}  // namespace c2f::bt::script
