#include <gtest/gtest.h>

#include <random>

#include "robot/mg400/feedback_packet.hpp"
#include "robot/mg400/protocol.hpp"

namespace c2f::robot::mg400 {
namespace {

TEST(Mg400Reply, ParsesEmptyValues) {
  const Reply r = parse_reply("0,{},EnableRobot();");
  EXPECT_EQ(r.error_id, 0);
  EXPECT_TRUE(r.values.empty());
  EXPECT_EQ(r.echo, "EnableRobot()");
  EXPECT_TRUE(r.ok());
}

TEST(Mg400Reply, ParsesNumbersAndErrors) {
  const Reply pose = parse_reply("0,{-250.5, 10,50.25,0},GetPose();");
  EXPECT_EQ(pose.numbers(), (std::vector<double>{-250.5, 10, 50.25, 0}));
  const Reply failed = parse_reply("-40001,{},SpeedFactor(150);");
  EXPECT_EQ(failed.error_id, -40001);
  EXPECT_FALSE(failed.ok());
  const Reply nested = parse_reply("0,{[[],[],[],[],[]]},GetErrorID();");
  ASSERT_EQ(nested.values.size(), 1u);
  EXPECT_EQ(nested.values[0], "[[],[],[],[],[]]");
  EXPECT_EQ(parse_reply("0,{5},RobotMode()").numbers(), std::vector<double>{5});
}

TEST(Mg400Reply, RejectsMalformed) {
  for (const char* bad : {"", ";", "OK;", "0;", "x,{},EnableRobot();", "0,EnableRobot();", "0,{,EnableRobot();",
                          "0,{1,,2},GetPose();", "0,{},;", "0,{}EnableRobot();", "0,{},EnableRobot;",
                          "0,{},EnableRobot(", "0,{1},RobotMode();0,{},X();", "0,{(},X();", "0,{]},X();"}) {
    EXPECT_THROW(parse_reply(bad), ProtocolError) << "'" << bad << "'";
  }
  try {
    parse_reply("0,{1,2,GetPose();");
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("malformed reply '0,{1,2,GetPose();'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_reply("0,{abc},RobotMode();").numbers(), ProtocolError);
}

TEST(Mg400Reply, RandomBytesNeverCrash) {
  std::mt19937_64 rng(8);
  const std::string alphabet = "0123456789-,{}()[];.eEMovL \n\x01";
  for (int i = 0; i < 20000; ++i) {
    std::string s(rng() % 40, ' ');
    for (char& c : s) c = alphabet[rng() % alphabet.size()];
    try {
      const Reply r = parse_reply(s);
      EXPECT_FALSE(r.echo.empty());
    } catch (const ProtocolError&) {
    }
  }
}

TEST(Mg400Protocol, ErrorMessages) {
  EXPECT_EQ(error_message(0), "no error");
  EXPECT_NE(error_message(-1).find("failed to execute"), std::string::npos);
  EXPECT_EQ(error_message(-10000), "unknown command (-10000)");
  EXPECT_EQ(error_message(-20000), "wrong number of parameters (-20000)");
  EXPECT_EQ(error_message(-30002), "parameter 2 has the wrong type (-30002)");
  EXPECT_EQ(error_message(-40004), "parameter 4 is out of range (-40004)");
  EXPECT_EQ(error_message(-7), "controller error -7");
}

TEST(Mg400Protocol, FormatsCommands) {
  EXPECT_EQ(format_movl(300, -12.5, 150, 90), "MovL(300,-12.5,150,90)");
  EXPECT_EQ(format_movl(300.00004, 0, 150, -0.00001, 12), "MovL(300,0,150,0,SpeedL=12)");
  EXPECT_EQ(format_movj(1.23456, 2, 3, 4, 50), "MovJ(1.2346,2,3,4,SpeedJ=50)");
  EXPECT_EQ(format_speed_factor(80), "SpeedFactor(80)");
  EXPECT_EQ(command_name(" MovL(1,2,3,4)"), "MovL");
  EXPECT_EQ(robot_mode_name(9), "ROBOT_MODE_ERROR (9)");
  EXPECT_EQ(robot_mode_name(42), "unknown mode (42)");
}

TEST(Mg400Feedback, RoundTripsAtTheDocumentedOffsets) {
  FeedbackPacket p;
  p.robot_mode = 7;
  p.timestamp_ms = 123456789;
  p.speed_scaling = 0.5;
  p.tool_actual = {300.5, -20.25, 150, 45};
  p.tool_target = {310, -20, 150, 45};
  p.running = true;
  p.enabled = true;
  const std::vector<std::uint8_t> bytes = encode_feedback(p);
  ASSERT_EQ(bytes.size(), 1440u);
  // Spot-check the layout: MessageSize at 0 (1440 = 0x05A0), TestValue at 48 (little-endian).
  EXPECT_EQ(bytes[0], 0xA0);
  EXPECT_EQ(bytes[1], 0x05);
  EXPECT_EQ(bytes[48], 0xEF);
  EXPECT_EQ(bytes[55], 0x01);
  EXPECT_EQ(bytes[24], 7);
  EXPECT_EQ(bytes[1028], 1);
  const FeedbackPacket q = parse_feedback(bytes);
  EXPECT_EQ(q.robot_mode, 7u);
  EXPECT_EQ(q.timestamp_ms, 123456789u);
  EXPECT_EQ(q.tool_actual, p.tool_actual);
  EXPECT_EQ(q.tool_target, p.tool_target);
  EXPECT_TRUE(q.running);
  EXPECT_TRUE(q.enabled);
  EXPECT_FALSE(q.error);
}

TEST(Mg400Feedback, ShortPacketWrongSizeAndWrongTestValueAreClearErrors) {
  std::vector<std::uint8_t> bytes = encode_feedback(FeedbackPacket{});
  const auto message = [](std::span<const std::uint8_t> b) {
    try {
      parse_feedback(b);
    } catch (const ProtocolError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(std::span(bytes).first(700)), "short feedback packet: 700 bytes, expected 1440");
  std::vector<std::uint8_t> bad_size = bytes;
  bad_size[0] = 0x10;
  EXPECT_NE(message(bad_size).find("MessageSize"), std::string::npos);
  std::vector<std::uint8_t> bad_test = bytes;
  bad_test[50] ^= 0xFF;
  EXPECT_NE(message(bad_test).find("TestValue (byte 48) is 0x012345678954CDEF"), std::string::npos)
      << message(bad_test);
}

}  // namespace
}  // namespace c2f::robot::mg400
