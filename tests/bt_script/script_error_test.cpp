// Syntax errors carry the column; nothing overflows the stack.
#include <gtest/gtest.h>

#include <string>

#include "map_environment.hpp"

namespace c2f::bt::script {
namespace {

int error_column(const std::string& code) {
  try {
    Program::compile(code);
  } catch (const ScriptError& e) {
    return e.column;
  }
  return -1;
}

TEST(ScriptSyntax, ErrorsNameTheColumn) {
  EXPECT_EQ(error_column(""), 1);  // empty script
  EXPECT_EQ(error_column("  ;  "), 1);
  EXPECT_EQ(error_column("1 +"), 4);  // end of script where a value is expected
  EXPECT_EQ(error_column("a := (1 + 2"), 12);
  EXPECT_EQ(error_column("x := 'abc"), 6);  // unterminated string: the opening quote
  EXPECT_EQ(error_column("a $ b"), 3);
  EXPECT_EQ(error_column("12abc"), 1);  // bad suffix
  EXPECT_EQ(error_column("0x"), 1);
  EXPECT_EQ(error_column("99999999999999999999"), 1);
  EXPECT_EQ(error_column("1 + 2 = 3"), 1);  // assignment to a non-name
  EXPECT_EQ(error_column("a = b = 1"), 7);  // chained assignment
  EXPECT_EQ(error_column("a b"), 3);
  EXPECT_EQ(error_column("true ? 1"), 9);
  EXPECT_EQ(error_column("@ := 1"), 1);
  EXPECT_EQ(error_column("x := 1.e5"), 6);
  EXPECT_EQ(error_column("x := \x01"), 6);
}

TEST(ScriptSyntax, MessageMentionsColumn) {
  try {
    Program::compile("a := (1 + 2");
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_EQ(std::string(e.what()), "expected ')', found end of script (column 12)");
    EXPECT_EQ(e.message(), "expected ')', found end of script");
  }
}

TEST(ScriptSyntax, RuntimeErrorsNameTheColumn) {
  testing::MapEnvironment env;
  try {
    Program::compile("a := 1; b := a + missing").evaluate(env);
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_EQ(e.column, 18);
    EXPECT_NE(std::string(e.what()).find("unknown variable 'missing'"), std::string::npos);
  }
}

TEST(ScriptSyntax, DeepNestingIsAnErrorNotACrash) {
  const int n = 100000;
  EXPECT_THROW(Program::compile(std::string(n, '(') + "1" + std::string(n, ')')), ScriptError);
  EXPECT_THROW(Program::compile(std::string(n, '!') + "1"), ScriptError);
  EXPECT_THROW(Program::compile(std::string(n, '-') + "1"), ScriptError);
  std::string chain = "1";
  for (int i = 0; i < n; ++i) chain += "+1";
  EXPECT_THROW(Program::compile(chain), ScriptError);  // left-deep chains are bounded too
  std::string ternary;
  for (int i = 0; i < n; ++i) ternary += "true ? 1 : ";
  EXPECT_THROW(Program::compile(ternary + "0"), ScriptError);
  // Moderate nesting is fine.
  const int ok = Program::kMaxDepth / 4;
  testing::MapEnvironment env;
  EXPECT_EQ(Program::compile(std::string(ok, '(') + "7" + std::string(ok, ')')).evaluate(env), Value(std::int64_t{7}));
}

TEST(ScriptSyntax, ManyStatementsAreNotNesting) {
  std::string code;
  for (int i = 0; i < 5000; ++i) code += "x := " + std::to_string(i) + ";";
  testing::MapEnvironment env;
  EXPECT_EQ(Program::compile(code).evaluate(env), Value(std::int64_t{4999}));
}

}  // namespace
}  // namespace c2f::bt::script
