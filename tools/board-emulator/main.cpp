// petrel-board-emulator: a robot's motor and kicker boards on two
// pseudo-terminals, speaking docs/serial-protocol.md as their firmware does, so
// that the real-robot mode of petrel-robot runs end to end without hardware.
// See docs/serial-protocol.md ("Testing without boards").
//
//   petrel-board-emulator [--link-dir DIR] [--odometry-hz 100] [--ack-wheels]
//       [--firmware-version 1] [--kick-recharge-ms 2000] [--start-pose x,y,theta]
//       [--quiet-wheels] [--exit-on-stdin-eof] [--for SECONDS]
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <stdlib.h>
#include <sys/signalfd.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "boards.h"
#include "petrel/services/log.h"

namespace petrel::board_emulator {
namespace {

using json = Json;

/// A command-line value that is not what was expected: exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string SystemError(const std::string& what) {
  return what + ": " + std::strerror(errno);
}

// @p text as a finite number in [lo, hi], else a UsageError naming @p option
// and what it expects.
double ParseNumber(const std::string& option, const std::string& text, double lo, double hi,
                   const std::string& expected) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno != 0 || !std::isfinite(v) ||
      v < lo || v > hi) {
    throw UsageError(option + " '" + text + "': expected " + expected);
  }
  return v;
}

wisdom::Pose2D ParsePose(const std::string& text) {
  const std::string expected =
      "x,y,theta: three numbers separated by commas, metres and radians (e.g. -1.5,0.5,1.57)";
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) parts.push_back(part);
  if (parts.size() != 3 || text.back() == ',') {
    throw UsageError("--start-pose '" + text + "': expected " + expected);
  }
  const double inf = std::numeric_limits<double>::max();
  wisdom::Pose2D p;
  p.x = ParseNumber("--start-pose", parts[0], -inf, inf, expected);
  p.y = ParseNumber("--start-pose", parts[1], -inf, inf, expected);
  p.theta = ParseNumber("--start-pose", parts[2], -inf, inf, expected);
  return p;
}

struct Options {
  std::string link_dir;
  MotorBoardOptions motor;
  KickerBoardOptions kicker;
  bool exit_on_stdin_eof = false;
  double run_for_s = 0.0;  // 0: until a signal
};

// One JSON line, flushed at once: a test follows the log as it is written.
void Print(const json& j) {
  std::cout << j.dump() << std::endl;
}

// A pseudo-terminal whose master side we hold; the host opens the slave.
class Pty {
 public:
  Pty() {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0) throw std::runtime_error(SystemError("posix_openpt"));
    char name[128];
    if (::grantpt(master_) != 0 || ::unlockpt(master_) != 0 ||
        ::ptsname_r(master_, name, sizeof name) != 0) {
      const std::string e = SystemError("grantpt/unlockpt/ptsname");
      ::close(master_);
      throw std::runtime_error(e);
    }
    slave_ = name;
    ::fcntl(master_, F_SETFD, FD_CLOEXEC);
    ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
    // The pair has one line discipline: raw, so that nothing we write before
    // the host configures its end is echoed back to us or has bytes translated
    // (0x0d -> 0x0a, ...). The host's SerialPort sets raw mode again itself.
    termios tio{};
    if (::tcgetattr(master_, &tio) == 0) {
      ::cfmakeraw(&tio);
      ::tcsetattr(master_, TCSANOW, &tio);
    }
    // Opening and closing the slave once puts the master into the hung-up
    // state (POLLHUP) until a host opens it: that is how we tell whether a
    // host is there, and bytes are sent only then (a pty queues ~20 kB for a
    // slave nobody has open, which the host would read as a stale burst).
    const int s = ::open(name, O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (s >= 0) ::close(s);
  }
  ~Pty() { ::close(master_); }
  Pty(const Pty&) = delete;
  Pty& operator=(const Pty&) = delete;

  int master() const { return master_; }
  const std::string& slave() const { return slave_; }

 private:
  int master_ = -1;
  std::string slave_;
};

// A board behind its pty: connection state and bytes not yet written.
struct Port {
  Board* board = nullptr;
  Pty* pty = nullptr;
  bool connected = false;
  std::vector<std::uint8_t> pending;  // to the host
  std::vector<std::uint8_t> out;      // produced this round
  bool overflow_reported = false;
};

// Reads what the host sent; updates the connection state. Returns false if the
// host has the slave closed.
bool ReadHost(Port* port, double t, std::vector<std::uint8_t>* rx) {
  pollfd p{port->pty->master(), POLLIN, 0};
  ::poll(&p, 1, 0);
  rx->clear();
  bool open = !(p.revents & POLLHUP);
  if (p.revents & POLLIN) {
    std::uint8_t buf[1024];
    for (;;) {
      const ssize_t n = ::read(port->pty->master(), buf, sizeof buf);
      if (n > 0) {
        rx->insert(rx->end(), buf, buf + n);
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && errno == EIO) open = false;  // the host closed its end
      break;
    }
  }
  if (open != port->connected) {
    port->connected = open;
    port->pending.clear();
    port->overflow_reported = false;
    Print({{"event", "host"},
           {"t_s", Round(t, 6)},
           {"board", port->board->name()},
           {"connected", open}});
  }
  return open;
}

// Writes what is pending without blocking: a board must keep its rhythm even
// when the host does not read.
void WriteHost(Port* port, double t) {
  if (!port->connected) {
    port->out.clear();  // a cable nobody listens to
    return;
  }
  port->pending.insert(port->pending.end(), port->out.begin(), port->out.end());
  port->out.clear();
  std::size_t done = 0;
  while (done < port->pending.size()) {
    const ssize_t n =
        ::write(port->pty->master(), port->pending.data() + done, port->pending.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    break;  // EAGAIN: the host's queue is full; EIO: it just closed
  }
  port->pending.erase(port->pending.begin(),
                      port->pending.begin() + static_cast<std::ptrdiff_t>(done));
  constexpr std::size_t kMaxPending = 4096;
  if (port->pending.size() > kMaxPending) {
    // A real UART drops what the host does not read: so do we, and say so once.
    if (!port->overflow_reported) {
      Print({{"event", "host_not_reading"},
             {"t_s", Round(t, 6)},
             {"board", port->board->name()},
             {"dropped_bytes", port->pending.size()}});
      port->overflow_reported = true;
    }
    port->pending.clear();
  }
}

// DIR/<name> -> @p target, replacing a stale symlink (never another file).
std::string Link(const std::string& dir, const std::string& name, const std::string& target) {
  const std::string path = dir + "/" + name;
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0) {
    if (!S_ISLNK(st.st_mode)) {
      throw std::runtime_error("--link-dir: " + path +
                               " exists and is not a symlink; refusing to replace it");
    }
    ::unlink(path.c_str());
  }
  if (::symlink(target.c_str(), path.c_str()) != 0) {
    throw std::runtime_error(SystemError("--link-dir: cannot create " + path));
  }
  return path;
}

// The symlinks of --link-dir, removed on every way out if they still point at
// our ports (a newer emulator may own them by then), and the directory if we
// made it and it is empty.
class Links {
 public:
  Links() = default;
  Links(const Links&) = delete;
  Links& operator=(const Links&) = delete;
  ~Links() {
    for (const auto& [path, target] : links_) {
      char buf[256];
      const ssize_t n = ::readlink(path.c_str(), buf, sizeof buf - 1);
      if (n > 0 && std::string(buf, static_cast<std::size_t>(n)) == target) ::unlink(path.c_str());
    }
    if (!made_dir_.empty()) ::rmdir(made_dir_.c_str());
  }
  /// Makes @p dir unless it exists. @throws std::runtime_error if it cannot,
  /// or if it exists and is no directory.
  void MakeDir(const std::string& dir) {
    struct stat st {};
    if (::stat(dir.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode))
        throw std::runtime_error("--link-dir: " + dir + " is not a directory");
      return;
    }
    if (::mkdir(dir.c_str(), 0755) != 0) {
      throw std::runtime_error(SystemError("--link-dir: cannot create " + dir));
    }
    made_dir_ = dir;
  }
  void Add(const std::string& dir, const std::string& name, const std::string& target) {
    links_.emplace_back(Link(dir, name, target), target);
  }

 private:
  std::vector<std::pair<std::string, std::string>> links_;  // path, target
  std::string made_dir_;
};

int Run(const Options& options, int signal_fd) {
  const auto start = std::chrono::steady_clock::now();
  auto now = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const EventSink sink = [](const json& e) { Print(e); };
  MotorBoard motor(options.motor, sink);
  KickerBoard kicker(options.kicker, sink);
  Pty motor_pty, kicker_pty;
  Links links;
  if (!options.link_dir.empty()) {
    links.MakeDir(options.link_dir);
    links.Add(options.link_dir, "motor", motor_pty.slave());
    links.Add(options.link_dir, "kicker", kicker_pty.slave());
  }
  Print({{"event", "ready"}, {"motor", motor_pty.slave()}, {"kicker", kicker_pty.slave()}});

  Port ports[2];
  ports[0].board = &motor;
  ports[0].pty = &motor_pty;
  ports[1].board = &kicker;
  ports[1].pty = &kicker_pty;
  std::vector<std::uint8_t> rx;
  std::string reason;
  double t = 0.0;
  for (;;) {
    t = now();
    if (options.run_for_s > 0.0 && t >= options.run_for_s) {
      reason = "for";
      break;
    }
    bool all_connected = true;
    for (Port& port : ports) {
      if (ReadHost(&port, t, &rx) && !rx.empty()) {
        port.board->Receive(rx.data(), rx.size(), t, &port.out);
      }
      port.board->AdvanceTo(t, &port.out);  // the board runs with or without a host
      WriteHost(&port, t);
      all_connected = all_connected && port.connected;
    }

    // Sleep until the next thing to do: a board deadline, a host's bytes, a
    // signal, stdin closing. A hung-up master always polls POLLHUP, so it is
    // left out and looked at again every 10 ms instead.
    double wake = std::min(motor.NextDeadline(), kicker.NextDeadline());
    if (options.run_for_s > 0.0) wake = std::min(wake, options.run_for_s);
    double wait = std::clamp(wake - now(), 0.0, all_connected ? 0.1 : 0.01);
    pollfd fds[4];
    nfds_t n = 0;
    fds[n++] = {signal_fd, POLLIN, 0};
    if (options.exit_on_stdin_eof) fds[n++] = {STDIN_FILENO, POLLIN, 0};
    for (const Port& port : ports) {
      if (port.connected) fds[n++] = {port.pty->master(), POLLIN, 0};
    }
    const auto ns = static_cast<long>(wait * 1e9);
    const timespec timeout{ns / 1000000000L, ns % 1000000000L};
    if (::ppoll(fds, n, &timeout, nullptr) < 0 && errno != EINTR) {
      throw std::runtime_error(SystemError("ppoll"));
    }
    if (fds[0].revents & POLLIN) {
      signalfd_siginfo info{};
      if (::read(signal_fd, &info, sizeof info) > 0) {
        reason = info.ssi_signo == SIGINT ? "SIGINT" : "SIGTERM";
        break;
      }
    }
    if (options.exit_on_stdin_eof && (fds[1].revents & (POLLIN | POLLHUP))) {
      char buf[256];
      const ssize_t got = ::read(STDIN_FILENO, buf, sizeof buf);
      if (got == 0 || (got < 0 && errno != EINTR && errno != EAGAIN)) {
        reason = "stdin_eof";
        break;
      }
    }
  }
  t = now();
  Print({{"event", "summary"},
         {"t_s", Round(t, 6)},
         {"reason", reason},
         {"motor",
          {{"wheel_commands", motor.wheel_commands()},
           {"watchdog_stops", motor.watchdog_stops()},
           {"odometry_frames", motor.odometry_frames()},
           {"pings", motor.pings()},
           {"protocol_errors", motor.protocol_errors()}}},
         {"kicker",
          {{"kicks", kicker.kicks()},
           {"kicks_charging", kicker.kicks_refused()},
           {"ball_handler", kicker.handler_settings()},
           {"pings", kicker.pings()},
           {"protocol_errors", kicker.protocol_errors()}}},
         {"pose", json::array({Round(motor.pose().x, 6), Round(motor.pose().y, 6),
                               Round(motor.pose().theta, 6)})}});
  return 0;
}

Options ParseOptions(int argc, char** argv, bool* help_only) {
  CLI::App app{
      "petrel-board-emulator: a robot's motor and kicker boards on two pseudo-terminals "
      "(docs/serial-protocol.md); JSON lines on stdout"};
  petrel::services::AddLogOptions(&app);
  Options o;
  std::string odometry_hz = "100", recharge_ms = "2000", version = "1", pose = "0,0,0", run_for,
              battery;
  app.add_option("--link-dir", o.link_dir,
                 "also create symlinks DIR/motor and DIR/kicker to the two ports")
      ->type_name("DIR");
  app.add_option("--odometry-hz", odometry_hz, "ODOMETRY frames per second (default 100)")
      ->type_name("HZ");
  app.add_flag("--ack-wheels", o.motor.ack_wheels, "ACK every SET_WHEEL_SPEEDS");
  app.add_option("--battery-percent", battery,
                 "send BATTERY with this charge once a second (default: no BATTERY frames)")
      ->type_name("PERCENT");
  app.add_option("--firmware-version", version, "version in PONG, 0..255 (default 1)")
      ->type_name("N");
  app.add_option("--kick-recharge-ms", recharge_ms,
                 "KICK is answered 'charging' this long after a kick (default 2000)")
      ->type_name("MS");
  app.add_option("--start-pose", pose, "x,y,theta of the emulated body [m, m, rad] (default 0,0,0)")
      ->type_name("X,Y,THETA");
  app.add_flag("--quiet-wheels", o.motor.quiet_wheels,
               "log SET_WHEEL_SPEEDS only when the set point changes");
  app.add_flag("--exit-on-stdin-eof", o.exit_on_stdin_eof, "end when stdin closes");
  app.add_option("--for", run_for, "end by itself after this many seconds")->type_name("SECONDS");
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help
    app.exit(e);
    *help_only = true;
    return o;
  } catch (const CLI::ParseError& e) {
    throw UsageError(e.what());
  }
  o.motor.odometry_hz =
      ParseNumber("--odometry-hz", odometry_hz, 1e-3, 1000.0, "a rate in Hz, > 0 and <= 1000");
  o.kicker.recharge_s = 1e-3 * ParseNumber("--kick-recharge-ms", recharge_ms, 0.0, 1e7,
                                           "a time in milliseconds, >= 0");
  const double v = ParseNumber("--firmware-version", version, 0.0, 255.0, "an integer in 0..255");
  if (v != std::floor(v)) {
    throw UsageError("--firmware-version '" + version + "': expected an integer in 0..255");
  }
  o.motor.firmware_version = o.kicker.firmware_version = static_cast<std::uint8_t>(v);
  o.motor.start_pose = ParsePose(pose);
  if (!battery.empty()) {
    o.motor.battery_percent =
        ParseNumber("--battery-percent", battery, 0.0, 100.0, "a charge in percent, 0..100");
  }
  if (!run_for.empty()) {
    o.run_for_s = ParseNumber("--for", run_for, 1e-3, 1e9, "a time in seconds, > 0");
  }
  return o;
}

}  // namespace
}  // namespace petrel::board_emulator

int main(int argc, char** argv) {
  using namespace petrel::board_emulator;
  // SIGINT/SIGTERM arrive through a signalfd in the poll loop, so the
  // emulator ends between two rounds, with its summary and links removed.
  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGINT);
  sigaddset(&stop, SIGTERM);
  sigprocmask(SIG_BLOCK, &stop, nullptr);
  signal(SIGPIPE, SIG_IGN);  // a reader of stdout that went away is no reason to crash
  petrel::services::InitLogging("petrel-board-emulator");
  Options options;
  try {
    bool help_only = false;
    options = ParseOptions(argc, argv, &help_only);
    if (help_only) return 0;
  } catch (const UsageError& e) {
    spdlog::error("{} (see --help)", e.what());
    return 2;
  }
  try {
    const int signal_fd = signalfd(-1, &stop, SFD_CLOEXEC);
    if (signal_fd < 0) throw std::runtime_error(SystemError("signalfd"));
    return Run(options, signal_fd);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
