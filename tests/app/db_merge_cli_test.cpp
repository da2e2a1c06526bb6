// `c2f db merge` in-process: its exit codes and --json (the merge itself: tests/db/merge_test.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "app/commands.hpp"
#include "app/registry.hpp"
#include "example_db.hpp"

namespace c2f::app {
namespace {

using db::testing::ScratchDir;

/// `c2f db merge` in-process, as main.cpp runs it: the exit code and stdout.
std::pair<int, std::string> run_merge(std::vector<std::string> args) {
  CLI::App app{"c2f"};
  app.require_subcommand(1);
  CommandContext context;
  add_db_command(app, context);
  args.insert(args.begin(), {"c2f", "db", "merge"});
  std::vector<char*> argv;
  for (auto& arg : args) argv.push_back(arg.data());
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  int code = 0;
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
    code = context.exit_code;
  } catch (const CLI::ParseError& e) {
    code = app.exit(e) == 0 ? 0 : kExitBadInput;
  }
  std::fflush(stdout);
  std::string out = ::testing::internal::GetCapturedStdout();
  (void)::testing::internal::GetCapturedStderr();
  return {code, out};
}

TEST(DbMergeCli, ExitCodesAndJson) {
  ScratchDir dir;
  db::testing::write_example_shard(dir.file("a.db"), 1, 2);
  db::testing::write_example_shard(dir.file("b.db"), 2, 2);
  auto [code, out] = run_merge({dir.file("out.db"), dir.file("a.db"), dir.file("b.db"), "--json"});
  ASSERT_EQ(code, 0) << out;
  const nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_EQ(j["trials"], 12);
  EXPECT_EQ(j["sweep"]["complete"], true);
  EXPECT_EQ(j["sweep"]["shards"], nlohmann::json::array({1, 2}));
  EXPECT_EQ(run_merge({dir.file("out.db"), dir.file("a.db")}).first, 2);
  EXPECT_EQ(run_merge({dir.file("out2.db"), dir.file("missing.db")}).first, 2);
  EXPECT_EQ(run_merge({dir.file("out2.db")}).first, 2);
  EXPECT_FALSE(std::filesystem::exists(dir.file("out2.db")));
}

}  // namespace
}  // namespace c2f::app
