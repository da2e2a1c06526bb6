#pragma once
// Groot2's monitoring protocol, version 2 (BehaviorTree.CPP 4.x `groot2_protocol.h`), as bytes.
//
// Every exchange is a multipart ZeroMQ request/reply on the server's REP socket.
//   request part 0: 6 bytes   protocol id (u8, = 2), request type (u8, a character below),
//                             request id (u32, little endian, chosen by the client)
//   reply part 0:  22 bytes   the request's 6 bytes (protocol id set to 2), then the tree's
//                             16-byte random id (changes when the server restarts)
//   error reply:   2 parts    "error", then the message
// The payload parts that follow depend on the request type (see RequestType).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "bt/node_status.hpp"

namespace c2f::groot {

inline constexpr std::uint8_t kProtocolId = 2;
inline constexpr std::size_t kRequestHeaderBytes = 6;
inline constexpr std::size_t kReplyHeaderBytes = 22;

/// The request types (BT.CPP Monitor::RequestType), with the payload of request and reply.
enum class RequestType : std::uint8_t {
  kFullTree = 'T',    ///< reply: the tree XML (groot_tree_xml)
  kStatus = 'S',      ///< reply: 3 bytes per node, uid (u16 LE) then status code
  kBlackboard = 'B',  ///< request: "name;name;..."; reply: MessagePack of {name: {key: value}}
  kHookInsert = 'I',  ///< breakpoints (not supported by c2f: error reply)
  kHookRemove = 'R',
  kBreakpointReached = 'N',  ///< sent by a BT.CPP server on its PUB socket
  kBreakpointUnlock = 'U',
  kHooksDump = 'D',  ///< reply: JSON array of hooks ("[]": c2f has none)
  kRemoveAllHooks = 'A',
  kDisableAllHooks = 'X',
  kToggleRecording = 'r',  ///< request: "start" | "stop"; reply to start: now, µs since epoch
  kGetTransitions = 't',   ///< reply: 9 bytes per transition since the last call
};

struct RequestHeader {
  std::uint8_t protocol = kProtocolId;
  std::uint8_t type = 0;  ///< a RequestType value, or anything a client sent
  std::uint32_t unique_id = 0;
};

using TreeUuid = std::array<std::uint8_t, 16>;

/// The 6 bytes of a request header.
std::string encode_request_header(const RequestHeader& header);
/// nullopt unless `bytes` is exactly 6 bytes long.
std::optional<RequestHeader> decode_request_header(std::string_view bytes);
/// The 22 bytes of the reply to `request` (its protocol field replaced by kProtocolId).
std::string encode_reply_header(const RequestHeader& request, const TreeUuid& tree_id);

/// Status codes on the wire: IDLE 0, RUNNING 1, SUCCESS 2, FAILURE 3, SKIPPED 4 (BT.CPP's
/// NodeStatus), and 10 + the previous code for a node that went back to IDLE (so Groot2 can
/// show what it finished with).
std::uint8_t status_code(bt::NodeStatus status);
std::uint8_t idle_from_code(bt::NodeStatus previous);

/// One recorded transition, 9 bytes: timestamp µs (low 6 bytes, LE), uid (u16 LE), new status code.
/// Also the record layout of a .btlog file.
std::string encode_transition(std::uint64_t timestamp_us, std::uint16_t uid, std::uint8_t status);

/// A random version-4 UUID (the tree id of one server's life).
TreeUuid random_tree_uuid();

}  // namespace c2f::groot
