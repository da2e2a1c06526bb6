// Recursive-descent parser for the grammar documented in program.hpp.
#include <fmt/format.h>
#include <algorithm>

#include "bt/script/ast.hpp"
#include "bt/script/lexer.hpp"
#include "bt/script/script_error.hpp"

namespace c2f::bt::script {
namespace {

using NodePtr = std::unique_ptr<Node>;

class Parser {
 public:
  Parser(std::vector<Token> tokens, int max_depth) : tokens_(std::move(tokens)), max_depth_(max_depth) {}

  std::vector<NodePtr> statements() {
    std::vector<NodePtr> result;
    while (!at_end()) {
      if (accept(";")) continue;  // empty statements and a trailing ';' are allowed
      result.push_back(expression());
      if (!at_end() && !is(";")) {
        throw error(fmt::format("expected ';' or end of script, found {}", describe(peek())));
      }
    }
    if (result.empty()) throw ScriptError("empty script", 1);
    return result;
  }

 private:
  // Counts recursion so that "((((...))))" or "!!!!...x" cannot exhaust the stack.
  struct DepthGuard {
    explicit DepthGuard(Parser& p) : parser(p) {
      if (++parser.depth_ > parser.max_depth_) {
        throw ScriptError(fmt::format("expression nested deeper than {} levels", parser.max_depth_),
                          parser.peek().column);
      }
    }
    ~DepthGuard() { --parser.depth_; }
    DepthGuard(const DepthGuard&) = delete;
    DepthGuard& operator=(const DepthGuard&) = delete;
    Parser& parser;
  };

  const Token& peek() const { return tokens_[pos_]; }
  bool at_end() const { return peek().kind == TokenKind::kEnd; }
  bool is(std::string_view symbol) const { return peek().kind == TokenKind::kSymbol && peek().text == symbol; }
  bool accept(std::string_view symbol) {
    if (!is(symbol)) return false;
    ++pos_;
    return true;
  }
  const Token& next() { return tokens_[pos_++]; }

  static std::string describe(const Token& t) {
    switch (t.kind) {
      case TokenKind::kEnd: return "end of script";
      case TokenKind::kString: return fmt::format("string '{}'", t.text);
      case TokenKind::kNumber: return "a number";
      default: return fmt::format("'{}'", t.text);
    }
  }
  ScriptError error(const std::string& message) const { return ScriptError(message, peek().column); }

  NodePtr make(NodeKind kind, Op op, int column, std::vector<NodePtr> children) {
    auto node = std::make_unique<Node>();
    node->kind = kind;
    node->op = op;
    node->column = column;
    int tallest = 0;
    for (const auto& child : children) tallest = std::max(tallest, child->height);
    node->height = tallest + 1;
    if (node->height > max_depth_) {
      throw ScriptError(fmt::format("expression nested deeper than {} levels", max_depth_), column);
    }
    node->children = std::move(children);
    return node;
  }
  NodePtr make2(NodeKind kind, Op op, int column, NodePtr a, NodePtr b) {
    std::vector<NodePtr> children;
    children.push_back(std::move(a));
    children.push_back(std::move(b));
    return make(kind, op, column, std::move(children));
  }

  NodePtr expression() {
    DepthGuard guard(*this);
    const int start_column = peek().column;
    NodePtr lhs = ternary();
    static constexpr std::pair<std::string_view, Op> kAssignOps[] = {{":=", Op::kCreate},    {"=", Op::kAssign},
                                                                     {"+=", Op::kAddAssign}, {"-=", Op::kSubAssign},
                                                                     {"*=", Op::kMulAssign}, {"/=", Op::kDivAssign}};
    for (const auto& [symbol, op] : kAssignOps) {
      if (!is(symbol)) continue;
      const int op_column = peek().column;
      if (lhs->kind != NodeKind::kName) {
        throw ScriptError(fmt::format("the left side of '{}' must be a variable name", symbol), start_column);
      }
      ++pos_;
      NodePtr rhs = ternary();
      for (const auto& [other, unused] : kAssignOps) {
        if (is(other)) throw error(fmt::format("chained assignment '{}' is not allowed", other));
      }
      auto node = make(NodeKind::kAssign, op, op_column, [&] {
        std::vector<NodePtr> c;
        c.push_back(std::move(rhs));
        return c;
      }());
      node->name = lhs->name;
      return node;
    }
    return lhs;
  }

  NodePtr ternary() {
    NodePtr condition = logical();
    if (!is("?")) return condition;
    DepthGuard guard(*this);
    const int column = next().column;
    NodePtr then_branch = expression();
    if (!accept(":")) throw error(fmt::format("expected ':' in '?:', found {}", describe(peek())));
    NodePtr else_branch = ternary();
    std::vector<NodePtr> children;
    children.push_back(std::move(condition));
    children.push_back(std::move(then_branch));
    children.push_back(std::move(else_branch));
    return make(NodeKind::kTernary, Op::kAnd, column, std::move(children));
  }

  NodePtr logical() {
    NodePtr lhs = compare();
    while (is("&&") || is("||")) {
      const Token& t = next();
      const Op op = t.text == "&&" ? Op::kAnd : Op::kOr;
      lhs = make2(NodeKind::kLogical, op, t.column, std::move(lhs), compare());
    }
    return lhs;
  }

  NodePtr compare() {
    NodePtr first = bitwise();
    static constexpr std::pair<std::string_view, Op> kCompareOps[] = {{"==", Op::kEq}, {"!=", Op::kNe}, {"<=", Op::kLe},
                                                                      {">=", Op::kGe}, {"<", Op::kLt},  {">", Op::kGt}};
    std::vector<NodePtr> operands;
    std::vector<Op> chain;
    int column = 0;
    while (true) {
      bool found = false;
      for (const auto& [symbol, op] : kCompareOps) {
        if (!is(symbol)) continue;
        if (chain.empty()) column = peek().column;
        ++pos_;
        if (operands.empty()) operands.push_back(std::move(first));
        chain.push_back(op);
        operands.push_back(bitwise());
        found = true;
        break;
      }
      if (!found) break;
    }
    if (chain.empty()) return first;
    auto node = make(NodeKind::kCompare, chain.front(), column, std::move(operands));
    node->chain = std::move(chain);
    return node;
  }

  NodePtr bitwise() {
    NodePtr lhs = concat();
    while (is("&") || is("|") || is("^")) {
      const Token& t = next();
      const Op op = t.text == "&" ? Op::kBitAnd : t.text == "|" ? Op::kBitOr : Op::kBitXor;
      lhs = make2(NodeKind::kBinary, op, t.column, std::move(lhs), concat());
    }
    return lhs;
  }

  NodePtr concat() {
    NodePtr lhs = sum();
    while (is("..")) {
      const int column = next().column;
      lhs = make2(NodeKind::kBinary, Op::kConcat, column, std::move(lhs), sum());
    }
    return lhs;
  }

  NodePtr sum() {
    NodePtr lhs = product();
    while (is("+") || is("-")) {
      const Token& t = next();
      lhs = make2(NodeKind::kBinary, t.text == "+" ? Op::kAdd : Op::kSub, t.column, std::move(lhs), product());
    }
    return lhs;
  }

  NodePtr product() {
    NodePtr lhs = unary();
    while (is("*") || is("/")) {
      const Token& t = next();
      lhs = make2(NodeKind::kBinary, t.text == "*" ? Op::kMul : Op::kDiv, t.column, std::move(lhs), unary());
    }
    return lhs;
  }

  NodePtr unary() {
    if (is("-") || is("!") || is("~")) {
      DepthGuard guard(*this);
      const Token& t = next();
      const Op op = t.text == "-" ? Op::kNegate : t.text == "!" ? Op::kNot : Op::kComplement;
      std::vector<NodePtr> children;
      children.push_back(unary());
      return make(NodeKind::kUnary, op, t.column, std::move(children));
    }
    return primary();
  }

  NodePtr primary() {
    const Token& t = peek();
    switch (t.kind) {
      case TokenKind::kNumber:
      case TokenKind::kString:
      case TokenKind::kTrue:
      case TokenKind::kFalse: {
        auto node = make(NodeKind::kLiteral, Op::kAdd, t.column, {});
        if (t.kind == TokenKind::kNumber)
          node->literal = t.number;
        else if (t.kind == TokenKind::kString)
          node->literal = t.text;
        else
          node->literal = (t.kind == TokenKind::kTrue);
        ++pos_;
        return node;
      }
      case TokenKind::kName: {
        auto node = make(NodeKind::kName, Op::kAdd, t.column, {});
        node->name = t.text;
        ++pos_;
        return node;
      }
      case TokenKind::kSymbol:
        if (t.text == "(") {
          ++pos_;
          NodePtr inner = expression();
          if (!accept(")")) throw error(fmt::format("expected ')', found {}", describe(peek())));
          return inner;
        }
        break;
      case TokenKind::kEnd: break;
    }
    throw error(fmt::format("expected a value, found {}", describe(t)));
  }

  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  int max_depth_;
};

}  // namespace

std::vector<std::unique_ptr<Node>> parse_statements(std::string_view code, int max_depth) {
  Parser parser(tokenize(code), max_depth);
  return parser.statements();
}

}  // namespace c2f::bt::script
