#include "app/experiment/worker_process.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>

namespace c2f::app::experiment {
namespace {

// An answer on the socket: one byte (1 ok, 0 error), the payload's size (8 bytes), the payload.
constexpr std::size_t kHeaderBytes = 1 + sizeof(std::uint64_t);

/// Writes all of `bytes`; false when the peer has gone.
bool write_all(int fd, const char* bytes, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::send(fd, bytes, n, MSG_NOSIGNAL);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    bytes += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

/// Reads exactly `n` bytes (blocking); false at end-of-file or on an error.
bool read_all(int fd, char* bytes, std::size_t n) {
  while (n > 0) {
    const ssize_t r = ::read(fd, bytes, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    bytes += r;
    n -= static_cast<std::size_t>(r);
  }
  return true;
}

/// The worker's life: answer requests until the parent closes the socket, then leave.
[[noreturn]] void serve_requests(int fd, const WorkerProcess::Serve& serve) {
  for (;;) {
    std::uint64_t request = 0;
    if (!read_all(fd, reinterpret_cast<char*>(&request), sizeof request)) break;
    bool ok = true;
    std::string payload;
    try {
      payload = serve(request);
    } catch (const std::exception& e) {
      ok = false;
      payload = e.what();
    } catch (...) {
      ok = false;
      payload = "an unknown exception";
    }
    std::array<char, kHeaderBytes> header{};
    header[0] = ok ? 1 : 0;
    const std::uint64_t size = payload.size();
    std::memcpy(header.data() + 1, &size, sizeof size);
    std::fflush(nullptr);  // what the trial printed, before the parent sees it finished
    if (!write_all(fd, header.data(), header.size()) || !write_all(fd, payload.data(), payload.size())) break;
  }
  std::fflush(nullptr);
  ::_exit(0);
}

}  // namespace

WorkerProcess WorkerProcess::start(const Serve& serve, const std::vector<int>& close_in_child) {
  std::array<int, 2> ends{};
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends.data()) != 0) {
    throw std::runtime_error(fmt::format("cannot create a socket for a worker process: {}", std::strerror(errno)));
  }
  const pid_t parent = ::getpid();
  std::fflush(nullptr);  // else the worker would inherit, and could print, the parent's buffered output
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int error = errno;
    ::close(ends[0]);
    ::close(ends[1]);
    throw std::runtime_error(fmt::format("cannot start a worker process: {}", std::strerror(error)));
  }
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(1);  // the parent died before prctl
    ::close(ends[0]);
    for (int fd : close_in_child) ::close(fd);
    serve_requests(ends[1], serve);
  }
  ::close(ends[1]);
  ::fcntl(ends[0], F_SETFL, ::fcntl(ends[0], F_GETFL) | O_NONBLOCK);
  return WorkerProcess(pid, ends[0]);
}

WorkerProcess::WorkerProcess(WorkerProcess&& other) noexcept
    : pid_(other.pid_), fd_(other.fd_), buffer_(std::move(other.buffer_)) {
  other.pid_ = -1;
  other.fd_ = -1;
}

WorkerProcess::~WorkerProcess() {
  if (fd_ >= 0) ::close(fd_);
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
}

void WorkerProcess::send(std::uint64_t request) {
  (void)write_all(fd_, reinterpret_cast<const char*>(&request), sizeof request);
}

WorkerProcess::Read WorkerProcess::read_available(WorkerMessage& message) {
  bool closed = false;
  std::array<char, 1 << 16> chunk{};
  for (;;) {
    const ssize_t r = ::read(fd_, chunk.data(), chunk.size());
    if (r > 0) {
      buffer_.append(chunk.data(), static_cast<std::size_t>(r));
      continue;
    }
    if (r < 0 && errno == EINTR) continue;
    if (r < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
    closed = true;  // end-of-file, or an error: the worker is gone either way
    break;
  }
  if (buffer_.size() >= kHeaderBytes) {
    std::uint64_t size = 0;
    std::memcpy(&size, buffer_.data() + 1, sizeof size);
    if (buffer_.size() - kHeaderBytes >= size) {
      message.ok = buffer_[0] == 1;
      message.payload = buffer_.substr(kHeaderBytes, size);
      buffer_.erase(0, kHeaderBytes + size);
      return Read::kMessage;
    }
  }
  return closed ? Read::kClosed : Read::kPending;
}

std::string WorkerProcess::reap() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  int status = 0;
  pid_t r = 0;
  while ((r = ::waitpid(pid_, &status, 0)) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (r < 0) return fmt::format("could not be waited for: {}", std::strerror(errno));
  if (WIFSIGNALED(status))
    return fmt::format("killed by signal {} ({})", WTERMSIG(status), ::strsignal(WTERMSIG(status)));
  if (WIFEXITED(status)) return fmt::format("exited with status {}", WEXITSTATUS(status));
  return fmt::format("ended with wait status {}", status);
}

}  // namespace c2f::app::experiment
