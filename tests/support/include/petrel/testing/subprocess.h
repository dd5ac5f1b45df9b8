#pragma once
/// @file
/// A child process for multi-process tests: started with arguments and extra
/// environment, its stdout read line by line (with a timeout, never a sleep),
/// terminated and reaped when the object dies. Its stderr goes to ours.

#include <sys/types.h>

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace petrel::testing {

class Subprocess {
 public:
  /// What becomes of the child's stdout.
  enum class Output {
    kPipe,     ///< read with ReadLine(); unread, a chatty child fills the pipe and blocks
    kDiscard,  ///< /dev/null: for children that run for hours unread (benchmarks)
  };

  /// Starts @p argv[0] (a path, or a name looked up in PATH) with @p argv and the environment of
  /// this process plus @p extra_env. @throws std::runtime_error if it cannot be started.
  explicit Subprocess(std::vector<std::string> argv,
                      const std::map<std::string, std::string>& extra_env = {},
                      Output output = Output::kPipe);
  ~Subprocess();
  Subprocess(const Subprocess&) = delete;
  Subprocess& operator=(const Subprocess&) = delete;

  /// The next line of the child's stdout (without the newline), or nullopt if
  /// none arrived within @p timeout or the child closed stdout.
  std::optional<std::string> ReadLine(std::chrono::milliseconds timeout);
  /// Reads lines until one contains @p text (returned) or @p timeout passes.
  std::optional<std::string> WaitForLine(const std::string& text,
                                         std::chrono::milliseconds timeout);
  /// Waits for the child to exit; its exit code, or nullopt on timeout
  /// (a signal death returns 128 + signal).
  std::optional<int> Wait(std::chrono::milliseconds timeout);
  /// Sends SIGTERM to the child's process group, then SIGKILL if the child has
  /// not exited after @p grace; whatever is left in the group is killed.
  void Terminate(std::chrono::milliseconds grace = std::chrono::milliseconds(2000));
  /// A crash: SIGKILL to the child's process group at once (no chance to say
  /// goodbye on the network), then reaps it.
  void Kill();

  pid_t pid() const { return pid_; }
  /// Every stdout line read so far.
  const std::vector<std::string>& lines() const { return lines_; }

 private:
  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  std::string buffer_;
  std::vector<std::string> lines_;
  std::optional<int> exit_code_;
};

/// Path of an executable in the build tree's bin directory.
std::string BinPath(const std::string& name);

}  // namespace petrel::testing
