// petrel-refbox: the referee on the bus. Plays a referee script, relays a real
// MSL referee box (TCP, NUL-terminated JSON) or sends one command; stays up so
// robots that join late get the current command (the topic is transient local).
// As a bridge it can also uplink a team's world state to the box (MSLWMD).
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <spdlog/spdlog.h>
#include <sys/socket.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "petrel/comms/participant.h"
#include "petrel/refbox/protocol.h"
#include "petrel/refbox/worldstate.h"
#include "petrel/services/bus_options.h"
#include "petrel/services/log.h"
#include "petrel/services/message_json.h"
#include "petrel/services/shutdown_signal.h"
#include "referee_script.h"

namespace petrel::services {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

// Reconnection back-off: the first retry after 0.5 s, doubling up to 8 s; back
// to 0.5 s after a good connection (one that delivered a command or lasted
// kGoodConnection).
constexpr milliseconds kFirstRetry{500};
constexpr milliseconds kMaxRetry{8000};
constexpr milliseconds kGoodConnection{2000};
constexpr milliseconds kConnectTimeout{2000};
// Bad frames reported one by one per connection; past these a box that sends
// only garbage is counted, and the count said when the connection ends.
constexpr int kMaxReports = 20;

void Event(const json& j) {
  std::cout << j.dump(-1, ' ', false, json::error_handler_t::replace) << std::endl;
}

class RefereePublisher {
 public:
  explicit RefereePublisher(comms::Participant* p)
      : participant_(p), writer_(p->CreateWriter<wisdom::RefereeCommand>()) {}
  void Send(wisdom::RefereeCommand c) {
    c.sequence = ++sequence_;
    c.stamp = wisdom::SteadyClock::Instance().Now();
    writer_->Write(c);
    Event({{"event", "sent"}, {"command", c}});
  }
  /// Has the simulator put the ball at @p at (world frame), at rest.
  void PlaceBall(const wisdom::Vec2& at) {
    if (!placement_) placement_ = participant_->CreateWriter<comms::BallPlacement>();
    comms::BallPlacement p;
    p.sequence_number = ++placements_;
    p.stamp = wisdom::SteadyClock::Instance().Now();
    p.position = at;
    placement_->Write(p);
    Event({{"event", "placed"}, {"ball_at", json::array({at.x, at.y})}});
  }
  bool WaitForReaders(int count, std::chrono::milliseconds timeout) {
    return writer_->WaitForReaders(count, timeout);
  }

 private:
  comms::Participant* participant_;
  std::unique_ptr<comms::Writer<wisdom::RefereeCommand>> writer_;
  std::unique_ptr<comms::Writer<comms::BallPlacement>> placement_;  // made at the first ball=
  std::uint64_t sequence_ = 0;
  std::uint64_t placements_ = 0;
};

int PlayScript(const std::vector<ScriptedCommand>& script, RefereePublisher* out,
               ShutdownSignal* shutdown) {
  const auto start = Clock::now();
  for (const ScriptedCommand& c : script) {
    const auto due =
        start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(c.at_s));
    const auto wait = std::chrono::duration_cast<milliseconds>(due - Clock::now());
    if (wait.count() > 0 && shutdown->WaitFor(wait)) return 0;
    if (c.ball_at) out->PlaceBall(*c.ball_at);
    out->Send(c.command);
  }
  Event({{"event", "script-done"}, {"commands", script.size()}});
  return 0;
}

// The team's latest WorldInfo per robot, for the uplink.
class UplinkSource {
 public:
  UplinkSource(comms::Participant* p, std::string team)
      : team_(std::move(team)),
        reader_(p->CreateReader<wisdom::WorldInfo>(comms::EndpointOptions{team_, -1})) {}
  const std::string& team() const { return team_; }
  // Takes what arrived; the arrival time is the bridge's own clock (robots'
  // stamps may be the simulator's).
  void Poll() {
    scratch_.clear();
    reader_->Take(&scratch_);
    const auto now = Clock::now();
    for (wisdom::WorldInfo& w : scratch_) {
      if (w.team != team_) continue;
      latest_[w.robot] = {std::move(w), now};
    }
  }
  std::vector<refbox::UplinkRobot> Robots() const {
    std::vector<refbox::UplinkRobot> out;
    const auto now = Clock::now();
    for (const auto& [robot, entry] : latest_) {
      const auto age = std::chrono::duration_cast<milliseconds>(now - entry.second);
      if (age <= refbox::kUplinkMaxAge) out.push_back({entry.first, age});
    }
    return out;
  }

 private:
  std::string team_;
  std::unique_ptr<comms::Reader<wisdom::WorldInfo>> reader_;
  std::vector<wisdom::WorldInfo> scratch_;
  std::map<int, std::pair<wisdom::WorldInfo, Clock::time_point>> latest_;
};

std::string Errno() {
  return std::strerror(errno);
}

// Resolves @p box to IPv4 addresses. @throws std::invalid_argument naming the host.
std::vector<sockaddr_storage> Resolve(const refbox::HostPort& box) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const int rc = getaddrinfo(box.host.c_str(), std::to_string(box.port).c_str(), &hints, &found);
  if (rc != 0) {
    throw std::invalid_argument("--bridge: cannot resolve host '" + box.host + "' (" +
                                gai_strerror(rc) +
                                "); expected a dotted IPv4 address or a host name with an IPv4 "
                                "address");
  }
  std::vector<sockaddr_storage> out;
  for (const addrinfo* a = found; a; a = a->ai_next) {
    sockaddr_storage s{};
    std::memcpy(&s, a->ai_addr, a->ai_addrlen);
    out.push_back(s);
  }
  freeaddrinfo(found);
  return out;
}

// A connected socket to one of @p addresses, or -1 with @p why set. The
// connect has a timeout, so a box that does not answer does not hold up the
// shutdown.
int Connect(const std::vector<sockaddr_storage>& addresses, std::string* why) {
  for (const sockaddr_storage& a : addresses) {
    const int fd = socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd < 0) {
      *why = "socket: " + Errno();
      continue;
    }
    int rc = connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof(sockaddr_in));
    if (rc != 0 && errno == EINPROGRESS) {
      pollfd p{fd, POLLOUT, 0};
      rc = poll(&p, 1, static_cast<int>(kConnectTimeout.count()));
      int error = 0;
      socklen_t length = sizeof error;
      if (rc == 1 && getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &length) == 0 && error == 0) {
        return fd;
      }
      *why = rc == 0 ? "no answer within 2 s" : std::strerror(error ? error : errno);
    } else if (rc == 0) {
      return fd;
    } else {
      *why = Errno();
    }
    close(fd);
  }
  return -1;
}

struct BridgeOptions {
  refbox::HostPort box;
  std::string text;  // as given, for messages
  const refbox::TeamAddresses* teams = nullptr;
  RefereePublisher* relay = nullptr;  // nullptr: --no-relay
  UplinkSource* uplink = nullptr;     // nullptr: no --uplink-team
};

// One connection to the box, until it closes or the shutdown. Per-frame
// errors are reported (one line each, with the frame's start) and skipped.
class Session {
 public:
  Session(int fd, const BridgeOptions& o) : fd_(fd), o_(o) {}

  // True if it ended by the shutdown.
  bool Run(ShutdownSignal* shutdown) {
    auto next_uplink = Clock::now();
    while (!shutdown->Requested()) {
      if (o_.uplink) {
        o_.uplink->Poll();
        if (Clock::now() >= next_uplink) {
          QueueWorldState();
          next_uplink += refbox::kUplinkPeriod;
          if (next_uplink < Clock::now()) next_uplink = Clock::now() + refbox::kUplinkPeriod;
        }
      }
      pollfd p{fd_, static_cast<short>(POLLIN | (outgoing_.empty() ? 0 : POLLOUT)), 0};
      const int ready = poll(&p, 1, 50);
      if (ready < 0 && errno != EINTR) return Lost("poll: " + Errno());
      if (ready <= 0) continue;
      if (p.revents & POLLOUT) {
        const ssize_t n = send(fd_, outgoing_.data(), outgoing_.size(), MSG_NOSIGNAL);
        if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) return Lost("send: " + Errno());
        if (n > 0) outgoing_.erase(0, static_cast<std::size_t>(n));
      }
      if (p.revents & (POLLIN | POLLHUP | POLLERR)) {
        char buffer[4096];
        const ssize_t n = read(fd_, buffer, sizeof buffer);
        if (n == 0) return Lost("the box closed the connection");
        if (n < 0) {
          if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) continue;
          return Lost("read: " + Errno());
        }
        errors_.clear();
        for (const std::string& frame :
             framer_.Feed(std::string_view(buffer, static_cast<std::size_t>(n)), &errors_)) {
          OnFrame(frame);
        }
        for (const std::string& e : errors_) Report(e, "");
      }
    }
    return true;
  }
  int commands() const { return commands_; }
  const std::string& why() const { return why_; }
  // What this connection did, one line at its end.
  void Summary() const {
    Event({{"event", "session"},
           {"commands", commands_},
           {"bad_frames", bad_frames_},
           {"bad_frames_unreported", std::max(0, bad_frames_ - kMaxReports)},
           {"uplinks", uplinks_},
           {"uplinks_dropped", uplink_dropped_}});
    if (bad_frames_ > kMaxReports) {
      spdlog::warn("{} more bad frames on that connection were not reported one by one",
                   bad_frames_ - kMaxReports);
    }
  }

 private:
  bool Lost(std::string why) {
    why_ = std::move(why);
    return false;
  }

  void OnFrame(const std::string& frame) {
    // A bare NUL (or blank frame) carries nothing: taken as a keep-alive.
    if (frame.find_first_not_of(" \t\r\n") == std::string::npos) return;
    try {
      const wisdom::RefereeCommand command = refbox::ParseRefBoxFrame(frame, *o_.teams);
      if (o_.relay) {
        o_.relay->Send(command);
      } else {
        Event({{"event", "received"}, {"command", command}});
      }
      ++commands_;
    } catch (const std::exception& e) {
      // Every error of one frame (its JSON, its fields, the bus refusing it)
      // ends here: the frame is skipped, the bridge goes on.
      Report(e.what(), frame);
    }
  }

  void Report(const std::string& what, const std::string& frame) {
    if (++bad_frames_ > kMaxReports) return;
    if (bad_frames_ == kMaxReports) {
      spdlog::warn("{} bad frames on this connection; counting further ones quietly", kMaxReports);
    }
    const std::string excerpt = refbox::Excerpt(frame);
    spdlog::warn("ignoring a frame from the box: {}{}", what, frame.empty() ? "" : ": " + excerpt);
    Event({{"event", "bad-frame"}, {"error", what}, {"frame", excerpt}});
  }

  void QueueWorldState() {
    std::vector<refbox::UplinkRobot> robots = o_.uplink->Robots();
    if (robots.empty()) return;  // nobody heard for a second: nothing to say
    if (!outgoing_.empty()) {
      ++uplink_dropped_;  // the box does not read: the newest state waits, not a queue
      return;
    }
    outgoing_ = refbox::FormatWorldStateFrame(o_.uplink->team(), std::move(robots));
    ++uplinks_;
    if (uplinks_ == 1) Event({{"event", "uplink"}, {"team", o_.uplink->team()}});
  }

  int fd_;
  const BridgeOptions& o_;
  refbox::NulFramer framer_;
  std::vector<std::string> errors_;
  std::string outgoing_;
  std::string why_;
  int commands_ = 0;
  int bad_frames_ = 0;
  std::uint64_t uplinks_ = 0;
  std::uint64_t uplink_dropped_ = 0;
};

int Bridge(const BridgeOptions& o, ShutdownSignal* shutdown) {
  // Waits @p d for the shutdown; the uplink keeps taking its samples meanwhile,
  // so a robot that went silent during an outage is not taken for fresh later.
  auto wait = [&](milliseconds d) {
    const auto until = Clock::now() + d;
    while (Clock::now() < until) {
      if (o.uplink) o.uplink->Poll();
      const auto left = std::chrono::duration_cast<milliseconds>(until - Clock::now());
      if (shutdown->WaitFor(std::clamp(left, milliseconds(1), refbox::kUplinkPeriod))) return true;
    }
    return false;
  };
  milliseconds retry = kFirstRetry;
  bool in_outage = false;  // reported once per outage, not once per retry
  while (!shutdown->Requested()) {
    std::string why;
    int fd = -1;
    try {
      fd = Connect(Resolve(o.box), &why);
    } catch (const std::invalid_argument& e) {
      why = e.what();  // the name resolved at the start: a transient failure
    }
    if (fd < 0) {
      if (!in_outage) {
        spdlog::warn(
            "cannot reach the referee box at {} ({}); retrying every {} s, backing off to {} s, "
            "quietly until it answers",
            o.text, why, kFirstRetry.count() / 1e3, kMaxRetry.count() / 1e3);
        Event({{"event", "unreachable"}, {"box", o.text}, {"error", why}});
        in_outage = true;
      }
      if (wait(retry)) return 0;
      retry = std::min(retry * 2, kMaxRetry);
      continue;
    }
    Event({{"event", "connected"}, {"box", o.text}});
    const auto since = Clock::now();
    Session session(fd, o);
    const bool done = session.Run(shutdown);
    close(fd);
    session.Summary();
    if (done) return 0;
    const bool good = session.commands() > 0 || Clock::now() - since >= kGoodConnection;
    if (good) {
      retry = kFirstRetry;
      in_outage = false;
    }
    if (!in_outage) {
      spdlog::warn("lost the referee box at {} ({}); reconnecting", o.text, session.why());
      Event({{"event", "disconnected"}, {"box", o.text}, {"error", session.why()}});
      in_outage = true;
    }
    if (wait(retry)) return 0;
    retry = std::min(retry * 2, kMaxRetry);
  }
  return 0;
}

}  // namespace
}  // namespace petrel::services

int main(int argc, char** argv) {
  using namespace petrel;
  services::ShutdownSignal shutdown;
  services::InitLogging("petrel-refbox");
  CLI::App app{"petrel-refbox: the referee's commands on the team bus"};
  services::AddLogOptions(&app);
  services::BusOptions bus;
  bus.team = "refbox";
  services::AddBusOptions(&app, &bus, "referee");
  std::string script_file, bridge, one_command, target, uplink_team;
  std::vector<std::string> team_addresses;
  bool exit_after = false, no_relay = false;
  int wait_for = 0;
  double wait_s = 30.0;
  auto* script_opt =
      app.add_option("--script", script_file, "play this referee script")->check(CLI::ExistingFile);
  auto* bridge_opt = app.add_option("--bridge", bridge,
                                    "relay the MSL referee box at host:port (an IPv4 address or a "
                                    "host name; the box listens on 28097)");
  auto* command_opt = app.add_option("--command", one_command, "send one command, e.g. START");
  app.add_option("--target", target, "target team of --command (default both)");
  app.add_option("--team-address", team_addresses,
                 "name=address: the RefBox's targetTeam address of a team (repeatable)");
  auto* uplink_opt = app.add_option(
      "--uplink-team", uplink_team,
      "with --bridge: send this team's world state to the box (MSLWMD, every 100 ms)");
  auto* no_relay_opt = app.add_flag(
      "--no-relay", no_relay,
      "with --bridge and --uplink-team: do not publish the box's commands (another bridge does)");
  app.add_flag("--exit-when-done", exit_after, "exit after the script or command");
  app.add_option("--wait-for", wait_for,
                 "start the script or command once this many robots (referee readers) are "
                 "matched")
      ->check(CLI::Range(0, 1000));
  app.add_option("--wait-s", wait_s, "give up waiting for them after this many seconds")
      ->check(CLI::PositiveNumber);
  script_opt->excludes(bridge_opt)->excludes(command_opt);
  bridge_opt->excludes(command_opt);
  uplink_opt->needs(bridge_opt);
  no_relay_opt->needs(uplink_opt);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 says what is wrong; every bad option exits 2, like ours below.
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (script_file.empty() && bridge.empty() && one_command.empty()) {
    spdlog::error("give --script, --bridge or --command");
    return 2;
  }
  try {
    std::vector<services::ScriptedCommand> script;
    if (!script_file.empty()) script = services::LoadRefereeScript(script_file);
    if (!one_command.empty()) {
      script = services::ParseRefereeScript("0 " + one_command + " " + target, "--command");
    }
    refbox::TeamAddresses teams;
    for (const auto& entry : team_addresses) teams.Add(entry);
    services::BridgeOptions options;
    if (!bridge.empty()) {
      options.box = refbox::ParseHostPort(bridge, "--bridge");
      options.text = bridge;
      services::Resolve(options.box);  // a name that does not resolve is refused at once
    }
    if (!uplink_team.empty() && (uplink_team.size() > wisdom::kMaxNameLength ||
                                 uplink_team.find_first_of(" \t") != std::string::npos)) {
      throw std::invalid_argument(
          "--uplink-team '" + uplink_team + "': expected a team name of 1.." +
          std::to_string(wisdom::kMaxNameLength) + " characters without spaces");
    }
    if (no_relay && wait_for > 0) {
      throw std::invalid_argument(
          "--wait-for counts the referee's readers; with --no-relay this "
          "bridge has no referee writer");
    }
    auto participant =
        comms::Participant::Create(services::ToParticipantConfig(bus, "petrel-refbox"));
    std::optional<services::RefereePublisher> out;
    if (!no_relay) out.emplace(participant.get());
    if (wait_for > 0 &&
        !out->WaitForReaders(wait_for, std::chrono::milliseconds(static_cast<int>(wait_s * 1e3)))) {
      spdlog::error("fewer than {} robots listen to the referee after {} s (domain {})", wait_for,
                    wait_s, bus.domain);
      return 3;
    }
    if (!bridge.empty()) {
      std::optional<services::UplinkSource> uplink;
      if (!uplink_team.empty()) uplink.emplace(participant.get(), uplink_team);
      options.teams = &teams;
      options.relay = out ? &*out : nullptr;
      options.uplink = uplink ? &*uplink : nullptr;
      return services::Bridge(options, &shutdown);
    }
    services::PlayScript(script, &*out, &shutdown);
    if (!exit_after) {
      while (!shutdown.WaitFor(std::chrono::seconds(1))) {
      }
    }
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  return 0;
}
