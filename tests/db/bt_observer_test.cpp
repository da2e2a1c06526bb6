// The engine → database adapter: a real tree's transitions end up as rows of the trial.
#include <gtest/gtest.h>

#include "bt/factory.hpp"
#include "bt/tree.hpp"
#include "db/bt_observer.hpp"
#include "db/queries.hpp"
#include "example_db.hpp"

namespace c2f::db {
namespace {

TEST(BtTransitionLogger, TreeTransitionsBecomeRows) {
  testing::ScratchDir dir;
  auto database = Database::open(dir.file("t.db"), OpenMode::kReadWrite);
  TrialLogger logger(database, RunInfo{});
  bt::Factory factory;
  bt::Tree tree = factory.create_tree_from_text(R"(
    <root BTCPP_format="4" main_tree_to_execute="Main">
      <BehaviorTree ID="Main">
        <Sequence>
          <Scripted name="first" statuses="RUNNING;SUCCESS"/>
          <AlwaysFailure/>
        </Sequence>
      </BehaviorTree>
    </root>)");
  tree.add_observer(std::make_shared<BtTransitionLogger>(logger));
  TrialInfo info;
  info.method = "task";
  info.object = "none";
  logger.begin_trial(info);
  bt::NodeStatus status = bt::NodeStatus::kRunning;
  for (int tick = 0; tick < 10 && status == bt::NodeStatus::kRunning; ++tick) status = tree.tick_once();
  EXPECT_EQ(status, bt::NodeStatus::kFailure);
  const std::int64_t trial_id = logger.end_trial(TrialResult{});
  const auto rows = trial_transitions(database, trial_id);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.front().previous, "IDLE");
  EXPECT_EQ(rows.front().current, "RUNNING");
  bool saw_failure = false;
  for (const auto& row : rows) {
    EXPECT_FALSE(row.path.empty());
    EXPECT_FALSE(row.type.empty());
    if (row.type == "AlwaysFailure" && row.current == "FAILURE") saw_failure = true;
  }
  EXPECT_TRUE(saw_failure);
  EXPECT_EQ(logger.dropped_rows(), 0);
}

}  // namespace
}  // namespace c2f::db
