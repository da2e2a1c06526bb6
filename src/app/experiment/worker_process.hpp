#pragma once
// One forked worker process (Linux) and the parent's end of the socket to it. The parent sends
// a request (a number); the worker answers each request with one message; the parent reads the
// answers without blocking (it waits on several workers with poll). The worker dies with its
// parent (PR_SET_PDEATHSIG) and leaves with _exit: it never runs the parent's destructors or
// atexit handlers (an open database, a test framework), and never flushes the parent's stdio.
#include <sys/types.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace c2f::app::experiment {

/// A worker's answer to one request.
struct WorkerMessage {
  bool ok = true;       ///< false: the request threw; `payload` is the exception's message
  std::string payload;  ///< ok: the bytes `serve` returned
};

class WorkerProcess {
 public:
  /// Answers one request in the worker; an exception becomes a message with ok == false.
  using Serve = std::function<std::string(std::uint64_t request)>;

  /// Forks a worker that calls `serve` for each request until the parent closes the socket.
  /// `close_in_child`: the parent's descriptors the worker must not keep (other workers'
  /// sockets, so that a worker's death is seen as end-of-file). Throws std::runtime_error if
  /// the fork or the socket fails.
  static WorkerProcess start(const Serve& serve, const std::vector<int>& close_in_child);

  WorkerProcess(WorkerProcess&& other) noexcept;
  WorkerProcess& operator=(WorkerProcess&&) = delete;
  WorkerProcess(const WorkerProcess&) = delete;
  WorkerProcess& operator=(const WorkerProcess&) = delete;
  /// Kills the worker if it still runs and waits for it.
  ~WorkerProcess();

  /// Sends a request. A worker that has died is not an error here: reading then reports kClosed.
  void send(std::uint64_t request);

  enum class Read { kPending, kMessage, kClosed };
  /// Reads what the socket holds without blocking: kMessage with `message` once a whole answer
  /// has arrived, kClosed when the worker has gone (died, or exited), else kPending.
  Read read_available(WorkerMessage& message);

  /// Waits for the worker to end (after kClosed) and says how it ended, e.g. "killed by signal
  /// 9 (Killed)" or "exited with status 3".
  std::string reap();

  int fd() const { return fd_; }
  pid_t pid() const { return pid_; }

 private:
  WorkerProcess(pid_t pid, int fd) : pid_(pid), fd_(fd) {}
  pid_t pid_ = -1;
  int fd_ = -1;
  std::string buffer_;
};

}  // namespace c2f::app::experiment
