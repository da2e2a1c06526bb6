#include "robot/mg400/tcp_socket.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace c2f::robot::mg400 {
namespace {

using Clock = std::chrono::steady_clock;

int to_poll_ms(Duration d) {
  const auto ms = std::chrono::ceil<std::chrono::milliseconds>(d).count();
  if (ms <= 0) return 0;
  return ms > 1'000'000 ? 1'000'000 : static_cast<int>(ms);
}

void set_non_blocking(int fd) {
  const int flags = ::fcntl(fd, F_GETFL, 0);
  if (flags < 0 || ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) < 0) {
    throw ConnectionError(fmt::format("fcntl(O_NONBLOCK): {}", std::strerror(errno)), false);
  }
}

std::string errno_text() { return std::strerror(errno); }

}  // namespace

TcpConnection::TcpConnection(int fd, std::string endpoint) : fd_(fd), endpoint_(std::move(endpoint)) {
  set_non_blocking(fd_);
  const int one = 1;
  ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
}

TcpConnection::~TcpConnection() { close(); }

TcpConnection::TcpConnection(TcpConnection&& other) noexcept
    : fd_(other.fd_), endpoint_(std::move(other.endpoint_)), pending_(std::move(other.pending_)) {
  other.fd_ = -1;
}

TcpConnection& TcpConnection::operator=(TcpConnection&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = other.fd_;
    endpoint_ = std::move(other.endpoint_);
    pending_ = std::move(other.pending_);
    other.fd_ = -1;
  }
  return *this;
}

TcpConnection TcpConnection::connect(const std::string& host, int port, Duration timeout) {
  const std::string endpoint = fmt::format("{}:{}", host, port);
  if (port <= 0 || port > 65535) throw ConnectionError(fmt::format("{}: port out of range 1..65535", endpoint), false);
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const int gai = ::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found);
  if (gai != 0 || found == nullptr) {
    throw ConnectionError(fmt::format("cannot resolve {}: {}", endpoint, ::gai_strerror(gai)), false);
  }
  sockaddr_in address{};
  std::memcpy(&address, found->ai_addr, sizeof address);
  ::freeaddrinfo(found);

  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw ConnectionError(fmt::format("socket() for {}: {}", endpoint, errno_text()), false);
  TcpConnection connection(fd, endpoint);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    if (errno != EINPROGRESS) {
      throw ConnectionError(fmt::format("cannot connect to {}: {}", endpoint, errno_text()), false);
    }
    pollfd p{fd, POLLOUT, 0};
    const int n = ::poll(&p, 1, to_poll_ms(timeout));
    if (n == 0) {
      throw ConnectionError(fmt::format("cannot connect to {}: no answer within {} ms", endpoint, to_poll_ms(timeout)),
                            true);
    }
    int error = 0;
    socklen_t length = sizeof error;
    if (n < 0 || ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &length) != 0 || error != 0) {
      throw ConnectionError(fmt::format("cannot connect to {}: {}", endpoint,
                                        std::strerror(error != 0 ? error : errno)),
                            false);
    }
  }
  return connection;
}

bool TcpConnection::wait_for(short events, Duration timeout) const {
  if (fd_ < 0) throw ConnectionError(fmt::format("{}: connection is closed", endpoint_), false);
  pollfd p{fd_, events, 0};
  const int n = ::poll(&p, 1, to_poll_ms(timeout));
  if (n < 0) {
    if (errno == EINTR) return false;
    throw ConnectionError(fmt::format("{}: poll: {}", endpoint_, errno_text()), false);
  }
  if (n == 0) return false;
  if ((p.revents & (POLLERR | POLLNVAL)) != 0) {
    throw ConnectionError(fmt::format("{}: connection error", endpoint_), false);
  }
  return true;
}

void TcpConnection::send_all(std::string_view data, Duration timeout) {
  send_all(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(data.data()), data.size()), timeout);
}

void TcpConnection::send_all(std::span<const std::uint8_t> data, Duration timeout) {
  const auto deadline = Clock::now() + timeout;
  std::size_t sent = 0;
  while (sent < data.size()) {
    const ssize_t n = ::send(fd_, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
      throw ConnectionError(fmt::format("{}: connection lost while sending: {}", endpoint_, errno_text()), false);
    }
    const auto left = deadline - Clock::now();
    if (left <= Duration::zero() || !wait_for(POLLOUT, left)) {
      throw ConnectionError(fmt::format("{}: send timed out", endpoint_), true);
    }
  }
}

std::string TcpConnection::read_until(char delimiter, Duration timeout, std::size_t max_bytes) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    const auto at = pending_.find(delimiter);
    if (at != std::string::npos) {
      std::string line = pending_.substr(0, at + 1);
      pending_.erase(0, at + 1);
      return line;
    }
    if (pending_.size() > max_bytes) {
      throw ConnectionError(fmt::format("{}: {} bytes without '{}'", endpoint_, pending_.size(), delimiter), false);
    }
    const auto left = deadline - Clock::now();
    if (left <= Duration::zero() || !wait_for(POLLIN, left)) {
      throw ConnectionError(fmt::format("{}: no reply within {} ms{}", endpoint_, to_poll_ms(timeout),
                                        pending_.empty()
                                            ? ""
                                            : fmt::format(" (got '{}' without '{}')", pending_, delimiter)),
                            true);
    }
    char chunk[1024];
    const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
    if (n == 0) throw ConnectionError(fmt::format("{}: connection closed by the controller", endpoint_), false);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) continue;
      throw ConnectionError(fmt::format("{}: connection lost: {}", endpoint_, errno_text()), false);
    }
    pending_.append(chunk, static_cast<std::size_t>(n));
  }
}

std::size_t TcpConnection::read_some(std::span<std::uint8_t> buffer, Duration timeout) {
  if (!wait_for(POLLIN, timeout)) return 0;
  const ssize_t n = ::recv(fd_, buffer.data(), buffer.size(), 0);
  if (n == 0) throw ConnectionError(fmt::format("{}: connection closed by the controller", endpoint_), false);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return 0;
    throw ConnectionError(fmt::format("{}: connection lost: {}", endpoint_, errno_text()), false);
  }
  return static_cast<std::size_t>(n);
}

bool TcpConnection::peer_closed() const {
  if (fd_ < 0) return true;
  pollfd p{fd_, static_cast<short>(POLLIN | POLLRDHUP), 0};
  if (::poll(&p, 1, 0) <= 0) return false;
  return (p.revents & (POLLRDHUP | POLLHUP | POLLERR | POLLNVAL)) != 0;
}

void TcpConnection::close() {
  if (fd_ >= 0) {
    ::shutdown(fd_, SHUT_RDWR);
    ::close(fd_);
    fd_ = -1;
  }
}

TcpListener::TcpListener(int port) {
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw ConnectionError(fmt::format("socket(): {}", errno_text()), false);
  const int one = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0 || ::listen(fd_, 4) != 0) {
    const std::string why = errno_text();
    ::close(fd_);
    throw ConnectionError(fmt::format("cannot listen on 127.0.0.1:{}: {}", port, why), false);
  }
  socklen_t length = sizeof address;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&address), &length);
  port_ = ntohs(address.sin_port);
  set_non_blocking(fd_);
}

TcpListener::~TcpListener() {
  if (fd_ >= 0) ::close(fd_);
}

TcpConnection TcpListener::accept(Duration timeout) {
  pollfd p{fd_, POLLIN, 0};
  if (::poll(&p, 1, to_poll_ms(timeout)) <= 0) return {};
  const int fd = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
  if (fd < 0) return {};
  return TcpConnection(fd, fmt::format("client of 127.0.0.1:{}", port_));
}

}  // namespace c2f::robot::mg400
