// The continuous pushing mode (push="continuous"): the pusher renews a velocity command from each
// tactile reading every control period while the arm moves, instead of one move_linear per
// reading with the arm still. Checked against the ODE cell's ground truth.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "skill_harness.hpp"

namespace c2f::nodes::testing {
namespace {

using bt::NodeStatus;

/// Each push sample with whether the arm was moving when the skill took it.
class SampleRecorder : public SkillEventSink {
 public:
  explicit SampleRecorder(const robot::Robot& robot) : robot_(robot) {}
  void on_skill_event(const SkillEventRecord&) override {}
  void on_localisation(const LocalisationRecord&) override {}
  void on_push_sample(const PushSampleRecord& s) override {
    times_s.push_back(s.time_s);
    moving.push_back(robot_.is_moving());
  }
  std::vector<double> times_s;
  std::vector<bool> moving;

 private:
  const robot::Robot& robot_;
};

/// The simulated cell behind a backend without a velocity mode (as the MG400's TCP/IP interface).
class NoVelocityMode : public robot::Robot {
 public:
  explicit NoVelocityMode(robot::Robot& inner) : inner_(inner) {}
  robot::CommandResult move_linear(const geometry::Pose4& target, double speed_m_s) override {
    return inner_.move_linear(target, speed_m_s);
  }
  robot::CommandResult move_velocity(const robot::Twist4&) override {
    return robot::CommandResult::refused("this backend has no continuous velocity mode");
  }
  void stop() override { inner_.stop(); }
  bool is_moving() const override { return inner_.is_moving(); }
  geometry::Pose4 end_effector_pose() const override { return inner_.end_effector_pose(); }
  cv::Mat camera_image() override { return inner_.camera_image(); }
  robot::CameraCalibration camera_calibration() const override { return inner_.camera_calibration(); }
  cv::Mat tactile_image() override { return inner_.tactile_image(); }
  robot::TactileCalibration tactile_calibration() const override { return inner_.tactile_calibration(); }
  double now_s() const override { return inner_.now_s(); }
  std::string fault() const override { return inner_.fault(); }

 private:
  robot::Robot& inner_;
};

double distance_mm(const geometry::Pose2& a, const Eigen::Vector2d& b) { return 1e3 * (a.position() - b).norm(); }

constexpr const char* kStage1 =
    "<Sequence><InitialPushPose target=\"380;0;0\"/>"
    "<PushStage1 target=\"380;0;0\" radius_mm=\"30\"/></Sequence>";

struct Stage1Run {
  NodeStatus status;
  std::string failure;
  geometry::Pose2 object;
  SampleRecorder samples;
  double sim_time_s;
};

/// Stage 1 with the mode from the root blackboard's "push" (what `c2f run --set push=..` writes),
/// or the default when `push` is empty.
void run_stage1(const std::string& push, Stage1Run& out, SkillHarness& h) {
  h.set("object_pose", "270;30;0");
  h.set("object_size", "50;50;50");
  if (!push.empty()) h.set("push", push);
  h.context().events = &out.samples;
  h.load(kStage1);
  out.status = h.run();
  out.failure = h.context().last_failure;
  out.object = h.object_pose();
  out.sim_time_s = h.robot().now_s();
}

TEST(ContinuousPush, Stage1ReachesItsRadiusReadingWhileTheArmMoves) {
  SkillHarness h(kScene, {0.27, 0.03, 0.0});
  Stage1Run run{NodeStatus::kIdle, {}, {}, SampleRecorder(h.robot()), 0};
  run_stage1("continuous", run, h);
  ASSERT_EQ(run.status, NodeStatus::kSuccess) << run.failure;
  EXPECT_LT(distance_mm(run.object, {0.38, 0.0}), 30.0 + 3.0);
  EXPECT_FALSE(h.robot().is_moving());
  // Every reading after the first is taken under way, one control period (40 ms) apart.
  ASSERT_GT(run.samples.times_s.size(), 10u);
  for (std::size_t i = 1; i < run.samples.times_s.size(); ++i) {
    EXPECT_TRUE(run.samples.moving[i]) << "sample " << i << " taken with the arm still";
    EXPECT_NEAR(run.samples.times_s[i] - run.samples.times_s[i - 1], 0.04, 1e-3) << "sample " << i;
  }
}

TEST(ContinuousPush, TheDefaultIsDiscreteAndReadsWithTheArmStill) {
  SkillHarness h(kScene, {0.27, 0.03, 0.0});
  Stage1Run run{NodeStatus::kIdle, {}, {}, SampleRecorder(h.robot()), 0};
  run_stage1("", run, h);
  ASSERT_EQ(run.status, NodeStatus::kSuccess) << run.failure;
  ASSERT_FALSE(run.samples.moving.empty());
  for (std::size_t i = 0; i < run.samples.moving.size(); ++i) EXPECT_FALSE(run.samples.moving[i]) << "sample " << i;
}

TEST(ContinuousPush, PushesAsFastAsTheDiscreteMode) {
  // Each command covers period / 120 ms of a discrete step's move: the same push takes about
  // the same simulated time in both modes.
  double duration_s[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    SkillHarness h(kScene, {0.27, 0.03, 0.0});
    Stage1Run run{NodeStatus::kIdle, {}, {}, SampleRecorder(h.robot()), 0};
    run_stage1(i == 0 ? "discrete" : "continuous", run, h);
    ASSERT_EQ(run.status, NodeStatus::kSuccess) << run.failure;
    duration_s[i] = run.samples.times_s.back() - run.samples.times_s.front();
  }
  EXPECT_GT(duration_s[0], 1.0);
  EXPECT_NEAR(duration_s[1] / duration_s[0], 1.0, 0.2)
      << duration_s[0] << " s discrete, " << duration_s[1] << " s continuous";
}

TEST(ContinuousPush, HaltingStopsTheArmUnderWay) {
  SkillHarness h(kScene, {0.33, 0.0, 0.0});
  h.set("object_pose", "330;0;0");
  h.set("object_size", "50;50;50");
  SampleRecorder samples(h.robot());
  h.context().events = &samples;
  h.load("<PushStage3 target=\"380;0;0\" push=\"continuous\"/>");
  for (int i = 0; i < 3000 && samples.times_s.size() < 5; ++i) ASSERT_EQ(h.tick(), NodeStatus::kRunning);
  ASSERT_TRUE(h.robot().is_moving());
  h.tree().halt();
  h.robot().advance(0.2);
  EXPECT_FALSE(h.robot().is_moving()) << "still moving 0.2 s after the halt";
  h.robot().advance(0.5);
  EXPECT_FALSE(h.robot().is_moving());
}

TEST(ContinuousPush, ContactLostForGoodFailsAndStopsTheArm) {
  // As the discrete test: the sensor 100 mm from the object advances its 20 mm budget in vain.
  SkillHarness h(kScene, {0.30, 0.10, 0.0});
  h.set("object_size", "50;50;50");
  h.load("<Sequence><MoveTo pose=\"200;-60;70;0\"/><PushStage1 target=\"380;0;0\" push=\"continuous\"/></Sequence>");
  ASSERT_EQ(h.run(), NodeStatus::kFailure);
  EXPECT_NE(h.context().last_failure.find("PushStage1: contact lost for good"), std::string::npos)
      << h.context().last_failure;
  h.robot().advance(0.1);  // the failure commanded the stop; the arm decelerates within its limits
  EXPECT_FALSE(h.robot().is_moving());
}

TEST(ContinuousPush, ABackendWithoutAVelocityModeFailsTheFirstPushWithTheReason) {
  // MoveTo (move_linear) puts the sensor at push height; the first pushing command is refused.
  SkillHarness h(kScene, {0.30, 0.0, 0.0});
  NoVelocityMode backend(h.robot());
  h.context().robot = &backend;
  h.set("object_size", "50;50;50");
  h.load("<Sequence><MoveTo pose=\"200;0;70;0\"/><PushStage1 target=\"380;0;0\" push=\"continuous\"/></Sequence>");
  ASSERT_EQ(h.run(), NodeStatus::kFailure);
  EXPECT_NE(
      h.context().last_failure.find(
          "PushStage1: push = \"continuous\": velocity command refused: this backend has no continuous velocity mode"),
      std::string::npos)
      << h.context().last_failure;
  EXPECT_FALSE(h.robot().is_moving());
}

TEST(ContinuousPush, TheDiscreteModeNeedsNoVelocityModeApproachesIncluded) {
  // The MG400 case: InitialPushPose's approach to the face and the discrete push use linear
  // moves only. (The approach used a velocity command once, and every push tree failed there.)
  SkillHarness h(kScene, {0.27, 0.03, 0.0});
  NoVelocityMode backend(h.robot());
  h.context().robot = &backend;
  h.set("object_pose", "270;30;0");
  h.set("object_size", "50;50;50");
  h.load(kStage1);
  ASSERT_EQ(h.run(), NodeStatus::kSuccess) << h.context().last_failure;
  EXPECT_LT(distance_mm(h.object_pose(), {0.38, 0.0}), 30.0 + 3.0);
}

TEST(ContinuousPush, ABadModeOrPeriodFailsNamingThePort) {
  for (const char* skill : {"PushStage1", "PushStage2", "PushStage3", "SingleStagePush"}) {
    for (const auto& [attr, port] : {std::pair{"push=\"smooth\"", "push = \"smooth\""},
                                     std::pair{"push=\"continuous\" push_period_ms=\"5\"", "push_period_ms = 5"}}) {
      SkillHarness h(kScene, {0.30, 0.0, 0.0});
      h.set("object_pose", "300;0;0");
      h.set("object_size", "50;50;50");
      h.load(std::string("<") + skill + " target=\"380;0;0\" " + attr + "/>");
      EXPECT_EQ(h.tick(), NodeStatus::kFailure) << skill << " " << attr;
      EXPECT_NE(h.context().last_failure.find(std::string(skill) + ": " + port), std::string::npos)
          << h.context().last_failure;
    }
  }
}

}  // namespace
}  // namespace c2f::nodes::testing
