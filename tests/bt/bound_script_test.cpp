// BoundScript: the per-name cache gives the results of an uncached BlackboardEnvironment, also
// when entries, remappings and enumerators change between evaluations.
#include <gtest/gtest.h>

#include "bt/blackboard_environment.hpp"
#include "bt/bound_script.hpp"
#include "bt_test_util.hpp"

namespace c2f::bt::testing {
namespace {

using script::Program;
using script::ScriptError;
using script::Value;

Value uncached(const std::string& code, Blackboard& bb) {
  BlackboardEnvironment env(bb);
  return Program::compile(code).evaluate(env);
}

TEST(BoundScript, EvaluatesAsTheUncachedEnvironment) {
  auto bb = Blackboard::create();
  BoundScript s(Program::compile("x := 1; y := x + 2; y * 10 > x"), bb);
  EXPECT_EQ(s.evaluate(), Value(true));
  EXPECT_EQ(bb->get<std::int64_t>("y"), 3);
  EXPECT_EQ(s.program().variables(), (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(uncached("x := 1; y := x + 2; y * 10 > x", *bb), Value(true));
}

TEST(BoundScript, ReadsValuesWrittenBetweenEvaluations) {
  auto bb = Blackboard::create();
  bb->set<std::int64_t>("x", 1);
  bb->set<double>("d", 0.5);
  bb->set<int>("i", 7);  // converted (not a script type)
  bb->set_from_string("s", "abc");
  BoundScript s(Program::compile("x + d + i"), bb);
  EXPECT_EQ(s.evaluate(), Value(8.5));
  bb->set<std::int64_t>("x", 11);
  bb->set<int>("i", 0);
  EXPECT_EQ(s.evaluate(), Value(11.5));
  BoundScript t(Program::compile("s .. '!'"), bb);
  EXPECT_EQ(t.evaluate(), Value(std::string("abc!")));
  bb->set_from_string("s", "xyz");
  EXPECT_EQ(t.evaluate(), Value(std::string("xyz!")));
}

TEST(BoundScript, SeesEntriesCreatedAndUnsetAfterTheFirstEvaluation) {
  auto bb = Blackboard::create();
  BoundScript s(Program::compile("late + 1"), bb);
  EXPECT_THROW(s.evaluate(), ScriptError);  // unknown variable
  bb->set<std::int64_t>("late", 4);
  EXPECT_EQ(s.evaluate(), Value(std::int64_t{5}));
  bb->unset("late");
  EXPECT_THROW(s.evaluate(), ScriptError);
  bb->set<double>("late", 1.5);  // a new entry, of another type
  EXPECT_EQ(s.evaluate(), Value(2.5));
}

TEST(BoundScript, AssignmentsWriteTheResolvedEntry) {
  auto bb = Blackboard::create();
  BoundScript s(Program::compile("n := 0; n += 1; n"), bb);
  EXPECT_EQ(s.evaluate(), Value(std::int64_t{1}));
  BoundScript inc(Program::compile("n += 2"), bb);
  EXPECT_EQ(inc.evaluate(), Value(std::int64_t{3}));
  EXPECT_EQ(inc.evaluate(), Value(std::int64_t{5}));
  EXPECT_EQ(bb->get<std::int64_t>("n"), 5);
  const auto seq = bb->get_entry("n")->sequence_id;
  EXPECT_EQ(inc.evaluate(), Value(std::int64_t{7}));
  EXPECT_EQ(bb->get_entry("n")->sequence_id, seq + 1);
  BoundScript bad(Program::compile("n = 'text'"), bb);
  try {
    bad.evaluate();
    FAIL() << "assigning a string to an int entry must fail";
  } catch (const ScriptError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot assign to 'n'"), std::string::npos) << e.what();
  }
  BoundScript missing(Program::compile("m = 1"), bb);
  EXPECT_THROW(missing.evaluate(), ScriptError);  // '=' needs an existing entry
}

TEST(BoundScript, FollowsRemappingsAddedLaterInTheFamily) {
  auto root = Blackboard::create();
  auto child = Blackboard::create(root);
  root->set<std::int64_t>("outer", 40);
  BoundScript s(Program::compile("inner + 2"), child);
  EXPECT_THROW(s.evaluate(), ScriptError);
  child->add_remapping("inner", "outer");
  EXPECT_EQ(s.evaluate(), Value(std::int64_t{42}));
  BoundScript r(Program::compile("@top"), child);
  EXPECT_THROW(r.evaluate(), ScriptError);
  root->set<bool>("top", true);  // created in the root after the script was bound
  EXPECT_EQ(r.evaluate(), Value(true));
  child->enable_autoremap(true);
  BoundScript a(Program::compile("outer - 1"), child);
  EXPECT_EQ(a.evaluate(), Value(std::int64_t{39}));
}

TEST(BoundScript, AnEnumeratorRegisteredLaterWinsOverTheVariable) {
  enum class Side { kLeft = 1, kRight = 2 };
  auto enums = std::make_shared<EnumRegistry>();
  auto bb = Blackboard::create();
  bb->set_enums(enums);
  bb->set<std::int64_t>("kRight", 9);
  BoundScript s(Program::compile("kRight"), bb);
  EXPECT_EQ(s.evaluate(), Value(std::int64_t{9}));
  enums->add(typeid(Side), "Side", {{"kLeft", 1}, {"kRight", 2}});
  EXPECT_EQ(s.evaluate(), Value(std::int64_t{2}));
  EXPECT_EQ(uncached("kRight", *bb), Value(std::int64_t{2}));
}

TEST(BoundScript, AnEntryThatScriptsCannotUseIsAScriptError) {
  auto bb = Blackboard::create();
  bb->set<std::vector<double>>("v", {1.0});
  BoundScript s(Program::compile("v"), bb);
  EXPECT_THROW(s.evaluate(), ScriptError);
}

}  // namespace
}  // namespace c2f::bt::testing
