// Values, operators and statements of the expression language.
#include <gtest/gtest.h>

#include <cmath>

#include "map_environment.hpp"

namespace c2f::bt::script {
namespace {
using testing::MapEnvironment;
using testing::run;

TEST(ScriptLiterals, NumbersStringsBooleans) {
  EXPECT_EQ(run("42"), Value(std::int64_t{42}));
  EXPECT_EQ(run("0x1F"), Value(std::int64_t{31}));
  EXPECT_EQ(run("0XfF"), Value(std::int64_t{255}));
  EXPECT_EQ(run("2.5"), Value(2.5));
  EXPECT_EQ(run("1e3"), Value(1000.0));
  EXPECT_EQ(run("1.5E-1"), Value(0.15));
  EXPECT_EQ(run("'hello world'"), Value(std::string("hello world")));
  EXPECT_EQ(run("\"double\""), Value(std::string("double")));
  EXPECT_EQ(run("''"), Value(std::string()));
  EXPECT_EQ(run("true"), Value(true));
  EXPECT_EQ(run("false"), Value(false));
  EXPECT_EQ(run("9223372036854775807"), Value(std::int64_t{9223372036854775807}));
}

TEST(ScriptArithmetic, IntegerAndRealRules) {
  EXPECT_EQ(run("1 + 2 * 3"), Value(std::int64_t{7}));
  EXPECT_EQ(run("(1 + 2) * 3"), Value(std::int64_t{9}));
  EXPECT_EQ(run("10 - 4 - 3"), Value(std::int64_t{3}));  // left associative
  EXPECT_EQ(run("7 / 2"), Value(3.5));                   // '/' divides as reals, as BT.CPP
  EXPECT_EQ(run("6 / 2"), Value(3.0));
  EXPECT_EQ(run("1 + 0.5"), Value(1.5));
  EXPECT_EQ(run("-3 + 1"), Value(std::int64_t{-2}));
  EXPECT_EQ(run("- -3"), Value(std::int64_t{3}));
  EXPECT_EQ(run("-(2.5)"), Value(-2.5));
  EXPECT_EQ(run("true + 1"), Value(std::int64_t{2}));
  EXPECT_EQ(run("9223372036854775807 + 1"), Value(9223372036854775808.0));  // overflow → real
  EXPECT_EQ(run("-9223372036854775807 - 1"), Value(std::int64_t{INT64_MIN}));
  EXPECT_EQ(run("-(-9223372036854775807 - 1)"), Value(9223372036854775808.0));
  EXPECT_TRUE(std::isinf(std::get<double>(run("1 / 0"))));
}

TEST(ScriptArithmetic, StringsAndConcat) {
  EXPECT_EQ(run("'ab' + 'cd'"), Value(std::string("abcd")));
  EXPECT_EQ(run("'n=' .. 3"), Value(std::string("n=3")));
  EXPECT_EQ(run("1.5 .. 'm'"), Value(std::string("1.5m")));
  EXPECT_EQ(run("'a' .. 'b' .. 'c'"), Value(std::string("abc")));
  EXPECT_EQ(run("1..2"), Value(std::string("12")));
  EXPECT_THROW(run("'a' + 1"), ScriptError);
  EXPECT_THROW(run("'a' * 'b'"), ScriptError);
  EXPECT_THROW(run("-'a'"), ScriptError);
}

TEST(ScriptArithmetic, Bitwise) {
  EXPECT_EQ(run("6 & 3"), Value(std::int64_t{2}));
  EXPECT_EQ(run("6 | 3"), Value(std::int64_t{7}));
  EXPECT_EQ(run("6 ^ 3"), Value(std::int64_t{5}));
  EXPECT_EQ(run("~0"), Value(std::int64_t{-1}));
  EXPECT_EQ(run("4.0 | 1"), Value(std::int64_t{5}));
  EXPECT_THROW(run("1.5 & 1"), ScriptError);
  EXPECT_THROW(run("'x' | 1"), ScriptError);
}

TEST(ScriptComparison, NumbersStringsChains) {
  EXPECT_EQ(run("1 < 2"), Value(true));
  EXPECT_EQ(run("2 <= 2"), Value(true));
  EXPECT_EQ(run("3 > 4"), Value(false));
  EXPECT_EQ(run("3 >= 4"), Value(false));
  EXPECT_EQ(run("1 == 1.0"), Value(true));
  EXPECT_EQ(run("0.1 + 0.2 == 0.3"), Value(true));  // float-epsilon equality, as BT.CPP
  EXPECT_EQ(run("1 != 2"), Value(true));
  EXPECT_EQ(run("'abc' == 'abc'"), Value(true));
  EXPECT_EQ(run("'abc' < 'abd'"), Value(true));
  EXPECT_EQ(run("1 < 2 < 3"), Value(true));
  EXPECT_EQ(run("1 < 3 < 2"), Value(false));
  EXPECT_EQ(run("'3' == 3"), Value(true));  // a string compared with a number is converted
  EXPECT_EQ(run("'true' == 1"), Value(true));
  EXPECT_EQ(run("true == 1"), Value(true));
  EXPECT_THROW(run("'abc' == 3"), ScriptError);
  EXPECT_EQ(run("1 + 1 == 2"), Value(true));
}

TEST(ScriptLogic, OperatorsAndShortCircuit) {
  EXPECT_EQ(run("true && false"), Value(false));
  EXPECT_EQ(run("true || false"), Value(true));
  EXPECT_EQ(run("!true"), Value(false));
  EXPECT_EQ(run("!0"), Value(true));
  EXPECT_EQ(run("1 && 2.5"), Value(true));
  // One precedence level, left to right (BT.CPP's grammar): (true || false) && false.
  EXPECT_EQ(run("true || false && false"), Value(false));
  // The right side is not evaluated when the left decides: no unknown-variable error.
  EXPECT_EQ(run("false && missing"), Value(false));
  EXPECT_EQ(run("true || missing"), Value(true));
  EXPECT_THROW(run("true && missing"), ScriptError);
  EXPECT_EQ(run("1 < 2 && 'a' == 'a'"), Value(true));
}

TEST(ScriptTernary, SelectsABranch) {
  EXPECT_EQ(run("true ? 1 : 2"), Value(std::int64_t{1}));
  EXPECT_EQ(run("0 ? 1 : 2"), Value(std::int64_t{2}));
  EXPECT_EQ(run("'' ? 'y' : 'n'"), Value(std::string("n")));
  EXPECT_EQ(run("false ? 1 : true ? 2 : 3"), Value(std::int64_t{2}));
  MapEnvironment env;
  run("x := 5; y := x > 3 ? 'big' : 'small'", env);
  EXPECT_EQ(env.vars.at("y"), Value(std::string("big")));
}

TEST(ScriptAssignment, CreateAssignCompound) {
  MapEnvironment env;
  EXPECT_EQ(run("a := 1", env), Value(std::int64_t{1}));
  EXPECT_EQ(run("a = 5; a += 2; a", env), Value(std::int64_t{7}));
  run("a -= 3; a *= 4", env);
  EXPECT_EQ(env.vars.at("a"), Value(std::int64_t{16}));
  run("r := 1.0; r /= 4", env);
  EXPECT_EQ(env.vars.at("r"), Value(0.25));
  run("s := 'ab'; s += 'c'", env);
  EXPECT_EQ(env.vars.at("s"), Value(std::string("abc")));
  run("@root := 3", env);  // names reach the Environment verbatim, '@' included
  EXPECT_EQ(env.vars.at("@root"), Value(std::int64_t{3}));
  EXPECT_THROW(Program::compile("b := a := 2"), ScriptError);  // non-associative, as BT.CPP
}

TEST(ScriptAssignment, Errors) {
  MapEnvironment env;
  EXPECT_THROW(run("nope = 1", env), ScriptError);  // '=' needs an existing entry
  EXPECT_THROW(run("nope += 1", env), ScriptError);
  EXPECT_FALSE(env.vars.count("nope"));
  env.vars["empty"] = std::monostate{};
  EXPECT_NO_THROW(run("empty = 1", env));  // '=' on an existing empty entry is fine
  env.vars["e2"] = std::monostate{};
  EXPECT_THROW(run("e2 += 1", env), ScriptError);  // but compound needs a value
  EXPECT_THROW(run("x := e3", env), ScriptError);  // unknown variable on the right
  env.vars["e4"] = std::monostate{};
  EXPECT_THROW(run("x := e4", env), ScriptError);  // empty on the right
  run("s := 'ab'", env);
  EXPECT_THROW(run("s -= 'b'", env), ScriptError);
  run("i := 1", env);
  try {
    run("i = 'text'", env);  // the environment refuses; the error gets the column
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_EQ(e.column, 3);
    EXPECT_NE(std::string(e.what()).find("cannot assign to 'i'"), std::string::npos);
  }
}

TEST(ScriptVariables, LookupAndEnums) {
  MapEnvironment env;
  env.vars["count"] = std::int64_t{3};
  env.vars["name"] = std::string("box");
  env.enums["RED"] = 2;
  EXPECT_EQ(run("count * 2", env), Value(std::int64_t{6}));
  EXPECT_EQ(run("name == 'box'", env), Value(true));
  EXPECT_EQ(run("RED + 1", env), Value(std::int64_t{3}));
  EXPECT_EQ(run("color := RED; color == RED", env), Value(true));
  env.vars["mode"] = std::string("RED");
  EXPECT_EQ(run("mode == RED", env), Value(true));  // a string naming an enumerator
  env.vars["empty"] = std::monostate{};
  EXPECT_THROW(run("empty + 1", env), ScriptError);
  EXPECT_THROW(run("empty == 1", env), ScriptError);
  EXPECT_THROW(run("!empty", env), ScriptError);
}

TEST(ScriptStatements, SequenceAndLastValue) {
  MapEnvironment env;
  EXPECT_EQ(run("a := 1; b := 2; a + b", env), Value(std::int64_t{3}));
  EXPECT_EQ(run("a := 10;", env), Value(std::int64_t{10}));  // trailing ';' allowed
  EXPECT_EQ(run("  a\n  +\t1 ", env), Value(std::int64_t{11}));
  const Program p = Program::compile("n := 0; n += 1");
  const Program copy = p;  // programs share their tree
  MapEnvironment env2;
  EXPECT_EQ(p.evaluate(env2), Value(std::int64_t{1}));
  env2.vars["n"] = std::int64_t{5};
  EXPECT_EQ(Program::compile("n += 1").evaluate(env2), Value(std::int64_t{6}));
  EXPECT_EQ(copy.code(), "n := 0; n += 1");
  EXPECT_TRUE(Program().empty());
  EXPECT_EQ(Program().evaluate(env2), Value());
}

TEST(ScriptTruthy, Rules) {
  EXPECT_FALSE(truthy(Value()));
  EXPECT_TRUE(truthy(Value(true)));
  EXPECT_FALSE(truthy(Value(std::int64_t{0})));
  EXPECT_TRUE(truthy(Value(std::int64_t{-1})));
  EXPECT_FALSE(truthy(Value(0.0)));
  EXPECT_TRUE(truthy(Value(0.1)));
  EXPECT_FALSE(truthy(Value(std::string())));
  EXPECT_FALSE(truthy(Value(std::string("false"))));
  EXPECT_FALSE(truthy(Value(std::string("0"))));
  EXPECT_TRUE(truthy(Value(std::string("yes"))));
  EXPECT_EQ(to_string(Value(2.5)), "2.5");
  EXPECT_EQ(to_string(Value(std::int64_t{-7})), "-7");
  EXPECT_EQ(to_string(Value(false)), "false");
  EXPECT_EQ(type_name(Value(1.0)), "double");
}

}  // namespace
}  // namespace c2f::bt::script
