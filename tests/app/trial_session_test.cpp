// The trial session: the skills' context on the backend's robot, the clock at the robot's time,
// the tick loop's outcome for a success, an error while ticking and a robot stop.
#include "app/trial_session.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "sim/scene.hpp"
#include "sim/sim_robot.hpp"

namespace c2f::app {
namespace {

std::string tree_xml(const std::string& body) {
  return "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\"><BehaviorTree ID=\"Main\">" + body +
         "</BehaviorTree></root>";
}

struct SessionFixture : ::testing::Test {
  SessionFixture()
      : robot(sim::load_scene(std::string(C2F_SOURCE_DIR) + "/sim/scenes/push_single.xml"), 1),
        session(robot, workspace(), nullptr, "models-here") {}
  static nodes::SkillWorkspace workspace() {
    nodes::SkillWorkspace w;
    w.radius_max_m = 0.4;
    return w;
  }
  void load(const std::string& body) {
    session.set_tree(session.factory().create_tree_from_text(tree_xml(body), "session_test.xml"));
  }
  ExecutorOptions options() const {
    ExecutorOptions o;
    o.max_ticks = 100;
    return o;
  }
  sim::SimRobot robot;
  TrialSession session;
};

TEST_F(SessionFixture, TheContextIsTheBackendsAndTheClockStartsAtTheRobotsTime) {
  EXPECT_EQ(session.context().robot, &robot);
  EXPECT_EQ(session.context().models_dir, "models-here");
  EXPECT_DOUBLE_EQ(session.context().workspace.radius_max_m, 0.4);
  EXPECT_DOUBLE_EQ(session.clock()->now_s(), robot.now_s());
  load("<MoveTo pose=\"300;0;120;0\"/>");  // a skill: the factory knows every node type
}

TEST_F(SessionFixture, ASuccessRunsTheHookBetweenTicks) {
  load("<Scripted statuses=\"RUNNING;RUNNING;SUCCESS\"/>");
  int hooks = 0;
  const SessionResult r = session.run(
      options(), [&](double) { ++hooks; }, "t.xml");
  EXPECT_EQ(r.execution.status, bt::NodeStatus::kSuccess);
  EXPECT_EQ(r.execution.ticks, 3);
  EXPECT_EQ(hooks, 2);
  EXPECT_TRUE(r.error.empty());
  EXPECT_TRUE(r.stop_reason.empty());
}

TEST_F(SessionFixture, AnErrorWhileTickingIsReportedNotThrown) {
  load("<Sequence><Scripted statuses=\"RUNNING;SUCCESS\"/><Script code=\"y := missing\"/></Sequence>");
  const SessionResult r = session.run(options(), {}, "t.xml");
  EXPECT_EQ(r.execution.status, bt::NodeStatus::kFailure);
  EXPECT_EQ(r.execution.ticks, 2);
  EXPECT_EQ(r.error.rfind("t.xml: error while ticking: ", 0), 0u) << r.error;
  load("<Scripted statuses=\"RUNNING;SUCCESS\"/>");
  const SessionResult h = session.run(
      options(), [](double) { throw std::runtime_error("hook"); }, "");
  EXPECT_EQ(h.error, "error while ticking: hook");
  EXPECT_EQ(h.execution.ticks, 1);
}

TEST_F(SessionFixture, ARobotStopFromTheHookIsAStopReason) {
  load("<Scripted statuses=\"RUNNING;RUNNING;SUCCESS\"/>");
  const SessionResult r = session.run(
      options(), [](double) { throw RobotStop{"arm in alarm"}; }, "t.xml");
  EXPECT_EQ(r.stop_reason, "arm in alarm");
  EXPECT_TRUE(r.error.empty());
  EXPECT_EQ(r.execution.status, bt::NodeStatus::kFailure);
  EXPECT_EQ(r.execution.ticks, 1);
}

}  // namespace
}  // namespace c2f::app
