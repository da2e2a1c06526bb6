// A trial outcome survives the trip from a worker process bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "app/experiment/outcome_wire.hpp"

namespace c2f::app::experiment {
namespace {

/// Bit-for-bit equality of doubles (NaN included, -0.0 told from 0.0).
::testing::AssertionResult same_bits(double a, double b) {
  if (std::memcmp(&a, &b, sizeof a) == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " vs " << b;
}
#define EXPECT_SAME_BITS(a, b) EXPECT_TRUE(same_bits((a), (b)))

void expect_same(const std::optional<double>& a, const std::optional<double>& b) {
  ASSERT_EQ(a.has_value(), b.has_value());
  if (a) {
    EXPECT_SAME_BITS(*a, *b);
  }
}
void expect_same(const std::optional<db::PlanarPoseMm>& a, const std::optional<db::PlanarPoseMm>& b) {
  ASSERT_EQ(a.has_value(), b.has_value());
  if (!a) return;
  EXPECT_SAME_BITS(a->x_mm, b->x_mm);
  EXPECT_SAME_BITS(a->y_mm, b->y_mm);
  EXPECT_SAME_BITS(a->theta_deg, b->theta_deg);
}

void expect_same(const TrialOutcome& a, const TrialOutcome& b) {
  EXPECT_EQ(a.info.trial_index, b.info.trial_index);
  EXPECT_EQ(a.info.method, b.info.method);
  EXPECT_EQ(a.info.object, b.info.object);
  EXPECT_EQ(a.info.position_index, b.info.position_index);
  EXPECT_EQ(a.info.orientation_index, b.info.orientation_index);
  EXPECT_EQ(a.info.seed, b.info.seed);
  ASSERT_EQ(a.info.outline_mm.size(), b.info.outline_mm.size());
  for (std::size_t i = 0; i < a.info.outline_mm.size(); ++i) {
    EXPECT_SAME_BITS(a.info.outline_mm[i].first, b.info.outline_mm[i].first);
    EXPECT_SAME_BITS(a.info.outline_mm[i].second, b.info.outline_mm[i].second);
  }
  expect_same(a.info.initial, b.info.initial);
  expect_same(a.info.target, b.info.target);

  expect_same(a.result.final_pose, b.result.final_pose);
  expect_same(a.result.error_x_mm, b.result.error_x_mm);
  expect_same(a.result.error_y_mm, b.result.error_y_mm);
  expect_same(a.result.error_theta_deg, b.result.error_theta_deg);
  EXPECT_EQ(a.result.status, b.result.status);
  EXPECT_EQ(a.result.reason, b.result.reason);
  EXPECT_SAME_BITS(a.result.sim_time_s, b.result.sim_time_s);
  EXPECT_SAME_BITS(a.result.wall_time_s, b.result.wall_time_s);
  EXPECT_EQ(a.result.ticks, b.result.ticks);
  EXPECT_EQ(a.result.pushes, b.result.pushes);

  ASSERT_EQ(a.transitions.size(), b.transitions.size());
  for (std::size_t i = 0; i < a.transitions.size(); ++i) {
    EXPECT_SAME_BITS(a.transitions[i].time_s, b.transitions[i].time_s);
    EXPECT_EQ(a.transitions[i].uid, b.transitions[i].uid);
    EXPECT_EQ(a.transitions[i].path, b.transitions[i].path);
    EXPECT_EQ(a.transitions[i].type, b.transitions[i].type);
    EXPECT_EQ(a.transitions[i].previous, b.transitions[i].previous);
    EXPECT_EQ(a.transitions[i].current, b.transitions[i].current);
  }
  ASSERT_EQ(a.skill_events.size(), b.skill_events.size());
  for (std::size_t i = 0; i < a.skill_events.size(); ++i) {
    EXPECT_EQ(a.skill_events[i].path, b.skill_events[i].path);
    EXPECT_EQ(a.skill_events[i].skill, b.skill_events[i].skill);
    EXPECT_EQ(a.skill_events[i].stage, b.skill_events[i].stage);
    EXPECT_SAME_BITS(a.skill_events[i].start_time_s, b.skill_events[i].start_time_s);
    expect_same(a.skill_events[i].end_time_s, b.skill_events[i].end_time_s);
    EXPECT_EQ(a.skill_events[i].result, b.skill_events[i].result);
    EXPECT_EQ(a.skill_events[i].details, b.skill_events[i].details);
  }
  ASSERT_EQ(a.localisations.size(), b.localisations.size());
  for (std::size_t i = 0; i < a.localisations.size(); ++i) {
    EXPECT_SAME_BITS(a.localisations[i].time_s, b.localisations[i].time_s);
    EXPECT_EQ(a.localisations[i].kind, b.localisations[i].kind);
    EXPECT_SAME_BITS(a.localisations[i].estimate_x_mm, b.localisations[i].estimate_x_mm);
    EXPECT_SAME_BITS(a.localisations[i].estimate_y_mm, b.localisations[i].estimate_y_mm);
    expect_same(a.localisations[i].estimate_theta_deg, b.localisations[i].estimate_theta_deg);
    expect_same(a.localisations[i].truth, b.localisations[i].truth);
    expect_same(a.localisations[i].error_theta_deg, b.localisations[i].error_theta_deg);
  }
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    EXPECT_SAME_BITS(a.samples[i].time_s, b.samples[i].time_s);
    EXPECT_SAME_BITS(a.samples[i].ee_x_mm, b.samples[i].ee_x_mm);
    EXPECT_SAME_BITS(a.samples[i].ee_y_mm, b.samples[i].ee_y_mm);
    EXPECT_SAME_BITS(a.samples[i].ee_z_mm, b.samples[i].ee_z_mm);
    EXPECT_SAME_BITS(a.samples[i].ee_r_deg, b.samples[i].ee_r_deg);
    expect_same(a.samples[i].object, b.samples[i].object);
    EXPECT_EQ(a.samples[i].stage, b.samples[i].stage);
    expect_same(a.samples[i].contact_depth_mm, b.samples[i].contact_depth_mm);
    expect_same(a.samples[i].contact_angle_deg, b.samples[i].contact_angle_deg);
  }
}

/// Every field set, each to a different awkward value.
TrialOutcome full_outcome() {
  TrialOutcome o;
  o.info.trial_index = 41;
  o.info.method = "multi";
  o.info.object = "hexagon";
  o.info.position_index = 2;
  o.info.orientation_index = 1;
  o.info.seed = -1234567890123LL;
  o.info.outline_mm = {{1.0 / 3.0, -0.0}, {std::numeric_limits<double>::denorm_min(), 1e300}};
  o.info.initial = db::PlanarPoseMm{270.125, -0.1, 179.9999};
  o.info.target = db::PlanarPoseMm{300.0, 1e-17, -90.0};
  o.result.final_pose = db::PlanarPoseMm{299.5, 0.25, -89.5};
  o.result.error_x_mm = -0.5;
  o.result.error_y_mm = std::numeric_limits<double>::quiet_NaN();
  o.result.error_theta_deg = std::numeric_limits<double>::infinity();
  o.result.status = db::TrialStatus::kFault;
  o.result.reason = std::string("error while ticking: \0 embedded nul", 35);
  o.result.sim_time_s = 12.34;
  o.result.wall_time_s = 0.0625;
  o.result.ticks = 617;
  o.result.pushes = 9;
  o.transitions.push_back({0.02, 65535, "Main/PushToPose#2/PushStage3", "PushStage3", "IDLE", "RUNNING"});
  o.transitions.push_back({0.04, 3, "", "", "RUNNING", "SUCCESS"});
  db::SkillEvent running;
  running.path = "Main/CoarseReach";
  running.skill = "CoarseReach";
  running.start_time_s = 1.5;
  running.result = "running";
  db::SkillEvent ended = running;
  ended.stage = 2;
  ended.end_time_s = 2.75;
  ended.result = "failure";
  ended.details = "{\"why\": \"lost contact\"}";
  o.skill_events = {running, ended};
  db::Localisation coarse;
  coarse.time_s = 0.5;
  coarse.estimate_x_mm = 270.3;
  coarse.estimate_y_mm = -70.2;
  db::Localisation relocalise = coarse;
  relocalise.kind = "relocalise";
  relocalise.estimate_theta_deg = 12.5;
  relocalise.truth = db::PlanarPoseMm{270.0, -70.0, 12.0};
  relocalise.error_theta_deg = 0.5;
  o.localisations = {coarse, relocalise};
  db::Sample in_contact;
  in_contact.time_s = 3.0;
  in_contact.ee_x_mm = 250.0;
  in_contact.ee_y_mm = -60.0;
  in_contact.ee_z_mm = 15.0;
  in_contact.ee_r_deg = -45.0;
  in_contact.object = db::PlanarPoseMm{270.0, -70.0, 12.0};
  in_contact.stage = 3;
  in_contact.contact_depth_mm = 1.25;
  in_contact.contact_angle_deg = -3.5;
  db::Sample free;
  free.time_s = 3.02;
  o.samples = {in_contact, free};
  return o;
}

TEST(OutcomeWire, AFullOutcomeSurvivesBitForBit) {
  const TrialOutcome sent = full_outcome();
  const TrialOutcome received = decode_outcome(encode_outcome(sent));
  expect_same(sent, received);
  // The comparison itself can fail: a changed field is seen.
  TrialOutcome other = received;
  other.samples[1].ee_r_deg = 1e-300;
  EXPECT_FALSE(same_bits(other.samples[1].ee_r_deg, sent.samples[1].ee_r_deg));
  EXPECT_NE(encode_outcome(other), encode_outcome(sent));
}

TEST(OutcomeWire, AnEmptyOutcomeSurvivesWithNothingSet) {
  const TrialOutcome received = decode_outcome(encode_outcome(TrialOutcome{}));
  expect_same(TrialOutcome{}, received);
  EXPECT_FALSE(received.info.initial.has_value());
  EXPECT_FALSE(received.result.error_x_mm.has_value());
}

TEST(OutcomeWire, TruncatedOrLongerBytesAreRejected) {
  const std::string bytes = encode_outcome(full_outcome());
  for (std::size_t n : {std::size_t{0}, std::size_t{1}, bytes.size() / 2, bytes.size() - 1}) {
    EXPECT_THROW(decode_outcome(std::string_view(bytes).substr(0, n)), std::runtime_error) << n;
  }
  EXPECT_THROW(decode_outcome(bytes + "x"), std::runtime_error);
}

}  // namespace
}  // namespace c2f::app::experiment
