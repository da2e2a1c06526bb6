#pragma once
// Minimal POSIX TCP sockets with a timeout on every call (poll()); no blocking call can hang.
// Non-blocking file descriptors, MSG_NOSIGNAL (a closed peer is an error, never SIGPIPE).
#include <chrono>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace c2f::robot::mg400 {

/// The connection failed, was closed by the peer, or a call timed out. `timed_out()` tells
/// which; the message names the endpoint.
class ConnectionError : public std::runtime_error {
 public:
  ConnectionError(const std::string& what, bool timed_out) : std::runtime_error(what), timed_out_(timed_out) {}
  bool timed_out() const { return timed_out_; }

 private:
  bool timed_out_;
};

using Duration = std::chrono::steady_clock::duration;

class TcpConnection {
 public:
  TcpConnection() = default;
  /// Takes ownership of a connected socket (made non-blocking).
  TcpConnection(int fd, std::string endpoint);
  ~TcpConnection();
  TcpConnection(TcpConnection&& other) noexcept;
  TcpConnection& operator=(TcpConnection&& other) noexcept;
  TcpConnection(const TcpConnection&) = delete;
  TcpConnection& operator=(const TcpConnection&) = delete;

  /// Connects to host:port (IPv4 address or name) within `timeout`.
  static TcpConnection connect(const std::string& host, int port, Duration timeout);

  bool is_open() const { return fd_ >= 0; }
  const std::string& endpoint() const { return endpoint_; }

  /// Sends all of `data` within `timeout`.
  void send_all(std::string_view data, Duration timeout);
  void send_all(std::span<const std::uint8_t> data, Duration timeout);
  /// Reads up to and including `delimiter` within `timeout`; returns the text with it.
  /// Bytes after the delimiter are kept for the next call. Throws after `max_bytes` without one.
  std::string read_until(char delimiter, Duration timeout, std::size_t max_bytes = 4096);
  /// Reads what is available within `timeout` into `buffer`: the count, 0 on timeout.
  /// Throws ConnectionError when the peer has closed the connection.
  std::size_t read_some(std::span<std::uint8_t> buffer, Duration timeout);
  /// True if the peer has closed or reset the connection (does not consume data).
  bool peer_closed() const;
  /// Shuts the socket down (wakes a reader in another thread) and closes it.
  void close();

 private:
  /// Waits for `events`; false on timeout. Throws on poll errors and hang-ups.
  bool wait_for(short events, Duration timeout) const;

  int fd_ = -1;
  std::string endpoint_;
  std::string pending_;
};

/// A listening socket on 127.0.0.1 (the fake controller). Port 0 picks an ephemeral port.
class TcpListener {
 public:
  explicit TcpListener(int port = 0);
  ~TcpListener();
  TcpListener(const TcpListener&) = delete;
  TcpListener& operator=(const TcpListener&) = delete;

  int port() const { return port_; }
  /// Accepts one connection within `timeout`; a closed TcpConnection on timeout.
  TcpConnection accept(Duration timeout);

 private:
  int fd_ = -1;
  int port_ = 0;
};

}  // namespace c2f::robot::mg400
