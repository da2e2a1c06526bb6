#include "groot/server.hpp"

#include <fmt/format.h>

#include <map>
#include <nlohmann/json.hpp>
#include <zmq.hpp>
#include <zmq_addon.hpp>

#include "groot/blackboard_json.hpp"
#include "groot/protocol.hpp"
#include "groot/status_board.hpp"
#include "groot/tree_xml.hpp"

namespace c2f::groot {
namespace {

std::string endpoint(const std::string& address, unsigned port) {
  if (address.find(':') != std::string::npos) return fmt::format("tcp://[{}]:{}", address, port);
  return fmt::format("tcp://{}:{}", address, port);
}

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(';', start), text.size());
    if (end > start) out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

}  // namespace

bool is_loopback(const std::string& address) {
  return address == "localhost" || address == "::1" || address.rfind("127.", 0) == 0;
}

struct Server::Impl {
  bt::Tree& tree;
  std::string tree_xml;
  std::shared_ptr<StatusBoard> board;
  std::map<std::string, bt::Blackboard::Ptr, std::less<>> blackboards;  ///< by instance name
  TreeUuid tree_id = random_tree_uuid();
  std::string request_endpoint, publisher_endpoint;
  zmq::context_t context;
  zmq::socket_t server{context, zmq::socket_type::rep};
  zmq::socket_t publisher{context, zmq::socket_type::pub};

  explicit Impl(bt::Tree& t) : tree(t) {}

  /// The reply to one request (its parts), or the error text.
  zmq::multipart_t answer(const zmq::multipart_t& request);
  std::string blackboards_msgpack(const std::string& names) const;
};

std::string Server::Impl::blackboards_msgpack(const std::string& names) const {
  nlohmann::json out = nlohmann::json::object();
  bool needs_root = false;
  for (const std::string& name : split_names(names)) {
    const auto it = blackboards.find(name);
    if (it == blackboards.end()) continue;  // as BT.CPP: unknown names are left out
    out[name] = blackboard_json(*it->second);
    if (it->second->parent()) needs_root = true;
  }
  // As BT.CPP: a SubTree's scope comes with the root scope it resolves `@key`s in.
  if (needs_root && !out.contains("ROOT")) out["ROOT"] = blackboard_json(*tree.root_blackboard());
  const std::vector<std::uint8_t> bytes = nlohmann::json::to_msgpack(out);
  return std::string(bytes.begin(), bytes.end());
}

zmq::multipart_t Server::Impl::answer(const zmq::multipart_t& request) {
  auto error = [](const std::string& message) {
    zmq::multipart_t reply;
    reply.addstr("error");
    reply.addstr(message);
    return reply;
  };
  const std::optional<RequestHeader> header = decode_request_header(request[0].to_string_view());
  if (!header) return error("wrong request header");
  zmq::multipart_t reply;
  reply.addstr(encode_reply_header(*header, tree_id));
  const auto payload = [&]() -> std::optional<std::string> {
    if (request.size() != 2) return std::nullopt;
    return request[1].to_string();
  };
  switch (static_cast<RequestType>(header->type)) {
    case RequestType::kFullTree: reply.addstr(tree_xml); break;
    case RequestType::kStatus: reply.addstr(board->status_bytes()); break;
    case RequestType::kBlackboard: {
      const auto names = payload();
      if (!names) return error("must be 2 parts message");
      reply.addstr(blackboards_msgpack(*names));
      break;
    }
    case RequestType::kHooksDump: reply.addstr("[]"); break;
    case RequestType::kRemoveAllHooks:
    case RequestType::kDisableAllHooks: break;  // there are none
    case RequestType::kHookInsert:
    case RequestType::kHookRemove:
    case RequestType::kBreakpointUnlock: return error("c2f does not support breakpoints or hooks");
    case RequestType::kToggleRecording: {
      const auto command = payload();
      if (!command) return error("must be 2 parts message");
      if (*command == "start") {
        board->start_recording();
        const auto now =
            std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch());
        reply.addstr(std::to_string(now.count()));
      } else if (*command == "stop") {
        board->stop_recording();
      }
      break;
    }
    case RequestType::kGetTransitions: reply.addstr(board->take_recorded()); break;
    default: return error("Request not recognized");
  }
  return reply;
}

Server::Server(bt::Tree& tree, const bt::Factory& factory, const ServerOptions& options)
    : impl_(std::make_unique<Impl>(tree)) {
  if (options.port == 0 || options.port == 65535) {
    throw ServerError(fmt::format("port {}: must be 1..65534 (the publisher takes the next port)", options.port));
  }
  impl_->tree_xml = groot_tree_xml(tree, factory);
  impl_->board = std::make_shared<StatusBoard>(tree);
  for (const TreeInstance& instance : tree_instances(tree)) {
    const std::string name = instance.node == nullptr ? instance.id : instance.path;
    if (instance.root != nullptr) impl_->blackboards.emplace(name, instance.root->config().blackboard);
  }
  impl_->request_endpoint = endpoint(options.bind_address, options.port);
  impl_->publisher_endpoint = endpoint(options.bind_address, options.port + 1u);
  for (zmq::socket_t* s : {&impl_->server, &impl_->publisher}) {
    s->set(zmq::sockopt::linger, 0);
    s->set(zmq::sockopt::sndtimeo, 1000);
    if (options.bind_address.find(':') != std::string::npos) s->set(zmq::sockopt::ipv6, 1);
  }
  for (auto [socket, address] : {std::pair{&impl_->server, &impl_->request_endpoint},
                                 std::pair{&impl_->publisher, &impl_->publisher_endpoint}}) {
    try {
      socket->bind(*address);
    } catch (const zmq::error_t& e) {
      throw ServerError(fmt::format("cannot listen on {}: {}", *address, e.what()));
    }
  }
  tree.add_observer(impl_->board);
}

Server::~Server() { impl_->tree.remove_observer(impl_->board.get()); }

int Server::serve_until(std::chrono::steady_clock::time_point deadline) {
  int answered = 0;
  while (true) {
    const auto left = deadline - std::chrono::steady_clock::now();
    const auto wait = std::max(std::chrono::milliseconds(0), std::chrono::ceil<std::chrono::milliseconds>(left));
    zmq::pollitem_t item{static_cast<void*>(impl_->server), 0, ZMQ_POLLIN, 0};
    if (zmq::poll(&item, 1, wait) <= 0 || (item.revents & ZMQ_POLLIN) == 0) {
      if (std::chrono::steady_clock::now() >= deadline) return answered;
      continue;
    }
    zmq::multipart_t request;
    if (!request.recv(impl_->server, ZMQ_DONTWAIT) || request.empty()) continue;
    zmq::multipart_t reply;
    try {
      reply = impl_->answer(request);
    } catch (const std::exception& e) {
      reply.clear();
      reply.addstr("error");
      reply.addstr(e.what());
    }
    try {
      reply.send(impl_->server);
    } catch (const zmq::error_t&) {
      // the client went away mid-request: nothing to do, the REP socket resets itself
    }
    ++answered;
  }
}

const std::string& Server::request_endpoint() const { return impl_->request_endpoint; }
const std::string& Server::publisher_endpoint() const { return impl_->publisher_endpoint; }

}  // namespace c2f::groot
