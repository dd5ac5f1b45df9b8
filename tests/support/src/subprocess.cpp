#include "petrel/testing/subprocess.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace petrel::testing {

namespace {
using Clock = std::chrono::steady_clock;

int DecodeStatus(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}
}  // namespace

Subprocess::Subprocess(std::vector<std::string> argv,
                       const std::map<std::string, std::string>& extra_env, Output output) {
  if (argv.empty()) throw std::runtime_error("Subprocess: empty argv");
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("Subprocess: pipe: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (output == Output::kDiscard) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  } else {
    posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  }

  std::map<std::string, std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry(*e);
    const auto eq = entry.find('=');
    if (eq != std::string::npos) env[entry.substr(0, eq)] = entry.substr(eq + 1);
  }
  for (const auto& [key, value] : extra_env) env[key] = value;
  std::vector<std::string> env_strings;
  for (const auto& [key, value] : env) env_strings.push_back(key + "=" + value);
  std::vector<char*> envp;
  for (auto& s : env_strings) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);

  // The child leads its own process group, so Terminate() also reaches what it
  // starts itself (e.g. `fastdds discovery` runs fast-discovery-server).
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  const int rc = posix_spawnp(&pid_, args[0], &actions, &attributes, args.data(), envp.data());
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[1]);
  if (rc != 0) {
    close(pipe_fds[0]);
    throw std::runtime_error("Subprocess: cannot start " + argv[0] + ": " + std::strerror(rc));
  }
  stdout_fd_ = pipe_fds[0];
}

Subprocess::~Subprocess() {
  Terminate();
  if (stdout_fd_ >= 0) close(stdout_fd_);
}

std::optional<std::string> Subprocess::ReadLine(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    const auto newline = buffer_.find('\n');
    if (newline != std::string::npos) {
      std::string line = buffer_.substr(0, newline);
      buffer_.erase(0, newline + 1);
      lines_.push_back(line);
      return line;
    }
    if (stdout_fd_ < 0) return std::nullopt;
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    pollfd p{stdout_fd_, POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(left > 0 ? left : 0));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) return std::nullopt;
    char chunk[4096];
    const ssize_t n = read(stdout_fd_, chunk, sizeof chunk);
    if (n <= 0) {
      close(stdout_fd_);
      stdout_fd_ = -1;
      if (!buffer_.empty()) {  // a last line without newline
        std::string line;
        line.swap(buffer_);
        lines_.push_back(line);
        return line;
      }
      return std::nullopt;
    }
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

std::optional<std::string> Subprocess::WaitForLine(const std::string& text,
                                                   std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) return std::nullopt;
    auto line = ReadLine(left);
    if (!line) return std::nullopt;
    if (line->find(text) != std::string::npos) return line;
  }
}

std::optional<int> Subprocess::Wait(std::chrono::milliseconds timeout) {
  if (exit_code_) return exit_code_;
  if (pid_ <= 0) return std::nullopt;
  // A pidfd becomes readable when the child exits: wait on it (and drain the
  // child's stdout meanwhile, so a chatty child never blocks on a full pipe).
  const int pidfd = static_cast<int>(syscall(SYS_pidfd_open, pid_, 0));
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    int status = 0;
    const pid_t r = waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      exit_code_ = DecodeStatus(status);
      break;
    }
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0 || (r < 0 && errno != EINTR)) break;
    pollfd fds[2] = {{pidfd, POLLIN, 0}, {stdout_fd_, POLLIN, 0}};
    const int ready = poll(fds, stdout_fd_ >= 0 ? 2 : 1, static_cast<int>(left));
    if (ready > 0 && stdout_fd_ >= 0 && (fds[1].revents & (POLLIN | POLLHUP))) {
      ReadLine(std::chrono::milliseconds(0));
    }
  }
  if (pidfd >= 0) close(pidfd);
  return exit_code_;
}

void Subprocess::Terminate(std::chrono::milliseconds grace) {
  if (pid_ <= 0) return;
  if (!exit_code_) {
    kill(-pid_, SIGTERM);
    if (!Wait(grace)) {
      kill(-pid_, SIGKILL);
      Wait(std::chrono::milliseconds(5000));
    }
  }
  // Whatever the child left in its group goes too.
  kill(-pid_, SIGKILL);
}

void Subprocess::Kill() {
  if (pid_ <= 0 || exit_code_) return;
  kill(-pid_, SIGKILL);
  Wait(std::chrono::milliseconds(5000));
}

std::string BinPath(const std::string& name) {
#ifdef PETREL_BIN_DIR
  return std::string(PETREL_BIN_DIR) + "/" + name;
#else
  return name;
#endif
}

}  // namespace petrel::testing
