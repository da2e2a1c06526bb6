#include "robot/mg400/feedback_packet.hpp"

#include <fmt/format.h>

#include <bit>
#include <cstring>

#include "robot/mg400/protocol.hpp"

namespace c2f::robot::mg400 {
namespace {

static_assert(std::endian::native == std::endian::little, "the MG400 feedback decoder assumes a little-endian host");

template <typename T>
T read_at(std::span<const std::uint8_t> bytes, std::size_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof(T));
  return value;
}

template <typename T>
void write_at(std::vector<std::uint8_t>& bytes, std::size_t offset, T value) {
  std::memcpy(bytes.data() + offset, &value, sizeof(T));
}

}  // namespace

FeedbackPacket parse_feedback(std::span<const std::uint8_t> bytes) {
  if (bytes.size() != kFeedbackPacketBytes) {
    throw ProtocolError(
        fmt::format("short feedback packet: {} bytes, expected {}", bytes.size(), kFeedbackPacketBytes));
  }
  namespace off = feedback_offset;
  FeedbackPacket p;
  p.message_size = read_at<std::uint16_t>(bytes, off::kMessageSize);
  if (p.message_size != kFeedbackPacketBytes) {
    throw ProtocolError(
        fmt::format("feedback packet MessageSize (byte 0) is {}, expected {}", p.message_size, kFeedbackPacketBytes));
  }
  p.test_value = read_at<std::uint64_t>(bytes, off::kTestValue);
  if (p.test_value != kFeedbackTestValue) {
    throw ProtocolError(fmt::format(
        "feedback packet TestValue (byte 48) is 0x{:016X}, expected 0x{:016X} (misaligned stream or not an MG400)",
        p.test_value, kFeedbackTestValue));
  }
  p.robot_mode = read_at<std::uint64_t>(bytes, off::kRobotMode);
  p.timestamp_ms = read_at<std::uint64_t>(bytes, off::kTimeStamp);
  p.speed_scaling = read_at<double>(bytes, off::kSpeedScaling);
  for (std::size_t i = 0; i < 4; ++i) {
    p.tool_actual[i] = read_at<double>(bytes, off::kToolVectorActual + 8 * i);
    p.tool_target[i] = read_at<double>(bytes, off::kToolVectorTarget + 8 * i);
  }
  p.user = bytes[off::kUser];
  p.tool = bytes[off::kTool];
  p.queue_running = bytes[off::kRunQueuedCmd] != 0;
  p.queue_paused = bytes[off::kPauseCmdFlag] != 0;
  p.enabled = bytes[off::kEnableStatus] != 0;
  p.running = bytes[off::kRunningStatus] != 0;
  p.error = bytes[off::kErrorStatus] != 0;
  p.robot_type = bytes[off::kRobotType];
  return p;
}

std::vector<std::uint8_t> encode_feedback(const FeedbackPacket& p) {
  namespace off = feedback_offset;
  std::vector<std::uint8_t> bytes(kFeedbackPacketBytes, 0);
  write_at(bytes, off::kMessageSize, p.message_size);
  write_at(bytes, off::kRobotMode, p.robot_mode);
  write_at(bytes, off::kTimeStamp, p.timestamp_ms);
  write_at(bytes, off::kTestValue, p.test_value);
  write_at(bytes, off::kSpeedScaling, p.speed_scaling);
  for (std::size_t i = 0; i < 4; ++i) {
    write_at(bytes, off::kToolVectorActual + 8 * i, p.tool_actual[i]);
    write_at(bytes, off::kToolVectorTarget + 8 * i, p.tool_target[i]);
  }
  bytes[off::kUser] = p.user;
  bytes[off::kTool] = p.tool;
  bytes[off::kRunQueuedCmd] = p.queue_running ? 1 : 0;
  bytes[off::kPauseCmdFlag] = p.queue_paused ? 1 : 0;
  bytes[off::kEnableStatus] = p.enabled ? 1 : 0;
  bytes[off::kRunningStatus] = p.running ? 1 : 0;
  bytes[off::kErrorStatus] = p.error ? 1 : 0;
  bytes[off::kRobotType] = p.robot_type;
  return bytes;
}

}  // namespace c2f::robot::mg400
