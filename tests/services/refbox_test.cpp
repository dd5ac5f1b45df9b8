// Tests for services/refbox: the script parser, and the petrel-refbox process
// playing a script, and as a bridge against a fake referee box (a TCP server
// in this process on loopback): every command, bad frames, a 10 MB frame, the
// box going away and coming back, bad options, and the worldstate uplink
// validated against the box's schema. The protocol library's unit tests are
// services/refbox/test/protocol_test.cpp.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <deque>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "petrel/comms/participant.h"
#include "petrel/refbox/protocol.h"
#include "petrel/testing/domains.h"
#include "petrel/testing/subprocess.h"
#include "referee_script.h"

namespace petrel::services {
namespace {

using ::testing::HasSubstr;
using namespace std::chrono_literals;
namespace domains = petrel::testing::domains;

TEST(RefereeScriptTest, ParsesCommandsTeamsAndRobots) {
  const auto dut = ParseRefereeScript(
      "# a game\n0 STOP\n0.5 KICKOFF cyan   # ours\n\n2 START\n3 SUBSTITUTION magenta 4\n", "g");
  ASSERT_EQ(dut.size(), 4u);
  EXPECT_EQ(dut[1].command.command, wisdom::RefereeCommandKind::kKickoff);
  EXPECT_EQ(dut[1].command.target_team, "cyan");
  EXPECT_DOUBLE_EQ(dut[1].at_s, 0.5);
  EXPECT_EQ(dut[1].line, 3);
  EXPECT_EQ(dut[3].command.robot, 4);
}

TEST(RefereeScriptTest, ABallPlacementGoesWithItsCommand) {
  const auto dut = ParseRefereeScript(
      "1 CORNER cyan ball=8.5,-5.5\n2 DROP_BALL ball=-2,1.25\n3 START\n4 YELLOW_CARD cyan 2\n",
      "g");
  ASSERT_EQ(dut.size(), 4u);
  ASSERT_TRUE(dut[0].ball_at);
  EXPECT_EQ(dut[0].command.target_team, "cyan");
  EXPECT_DOUBLE_EQ(dut[0].ball_at->x, 8.5);
  EXPECT_DOUBLE_EQ(dut[0].ball_at->y, -5.5);
  ASSERT_TRUE(dut[1].ball_at);
  EXPECT_EQ(dut[1].command.target_team, "");
  EXPECT_DOUBLE_EQ(dut[1].ball_at->y, 1.25);
  EXPECT_FALSE(dut[2].ball_at);
  EXPECT_EQ(dut[3].command.robot, 2);
  EXPECT_THAT([] { ParseRefereeScript("1 CORNER cyan ball=8.5\n", "g"); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("g:1: error: 'ball=8.5' is not ball=X,Y")));
  EXPECT_THAT([] { ParseRefereeScript("1 CORNER ball=1,2 ball=3,4\n", "g"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("a second 'ball=3,4'")));
  EXPECT_THAT([] { ParseRefereeScript("1 CORNER ball=1,nan\n", "g"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("is not ball=X,Y")));
}

TEST(RefereeScriptTest, ErrorsNameFileLineAndWhatWasExpected) {
  EXPECT_THAT([] { ParseRefereeScript("0 STOP\n1 KICK_OFF cyan\n", "game.txt"); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("game.txt:2: error: unknown command 'KICK_OFF'")));
  EXPECT_THAT([] { ParseRefereeScript("2 STOP\n1 START\n", "g"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("g:2: error: time 1")));
  EXPECT_THAT([] { ParseRefereeScript("soon STOP\n", "g"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("not a finite number")));
  EXPECT_THAT([] { ParseRefereeScript("1 STOP cyan 3 extra\n", "g"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("unexpected 'extra'")));
  EXPECT_THAT([] { LoadRefereeScript("/nonexistent/game.txt"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("cannot read")));
}

comms::ParticipantConfig Config(int domain) {
  comms::ParticipantConfig c;
  c.domain_id = domain;
  c.team = "cyan";
  c.robot = 2;
  return c;
}

std::vector<wisdom::RefereeCommand> Receive(comms::Reader<wisdom::RefereeCommand>* reader,
                                            std::size_t count) {
  std::vector<wisdom::RefereeCommand> got;
  while (got.size() < count && reader->WaitForData(30s)) reader->Take(&got);
  return got;
}

TEST(RefBoxProcessTest, PlaysAScriptInOrder) {
  auto robot = comms::Participant::Create(Config(domains::kRefboxScript));
  auto reader = robot->CreateReader<wisdom::RefereeCommand>();
  // The script starts once this reader has matched (--wait-for 1): a fixed
  // delay lost every command under ASan on a loaded machine, where discovery
  // took longer than the script's first second.
  const std::string script = std::string(PETREL_BINARY_DIR) + "/refbox_test_game.txt";
  std::ofstream(script) << "1.0 STOP\n1.1 THROWIN magenta\n1.2 START\n1.3 STOP\n"
                           "1.4 PENALTY cyan\n1.5 START\n";
  testing::Subprocess refbox({testing::BinPath("petrel-refbox"), "--domain",
                              std::to_string(domains::kRefboxScript), "--script", script,
                              "--wait-for", "1", "--exit-when-done"});
  const auto got = Receive(reader.get(), 6);
  ASSERT_EQ(got.size(), 6u);
  const std::vector<wisdom::RefereeCommandKind> expected = {
      wisdom::RefereeCommandKind::kStop,    wisdom::RefereeCommandKind::kThrowIn,
      wisdom::RefereeCommandKind::kStart,   wisdom::RefereeCommandKind::kStop,
      wisdom::RefereeCommandKind::kPenalty, wisdom::RefereeCommandKind::kStart};
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].command, expected[i]) << i;
    EXPECT_EQ(got[i].sequence, i + 1);
  }
  EXPECT_EQ(got[1].target_team, "magenta");
  EXPECT_EQ(refbox.Wait(30s), 0);
}

// A referee box of our own: a TCP server on 127.0.0.1 (an ephemeral port, or
// a given one to come back on), one connection at a time.
class FakeBox {
 public:
  explicit FakeBox(int port = 0) {
    listener_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    const int on = 1;
    setsockopt(listener_, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = htons(static_cast<std::uint16_t>(port));
    if (bind(listener_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
        listen(listener_, 4) != 0) {
      throw std::runtime_error("FakeBox: bind/listen: " + std::string(std::strerror(errno)));
    }
    socklen_t length = sizeof address;
    getsockname(listener_, reinterpret_cast<sockaddr*>(&address), &length);
    port_ = ntohs(address.sin_port);
  }
  ~FakeBox() {
    CloseConnection();
    if (listener_ >= 0) close(listener_);
  }
  int port() const { return port_; }
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }

  bool Accept(std::chrono::milliseconds timeout) {
    pollfd p{listener_, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(timeout.count())) != 1) return false;
    connection_ = accept4(listener_, nullptr, nullptr, SOCK_CLOEXEC);
    return connection_ >= 0;
  }
  void Send(const std::string& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = send(connection_, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
      if (n <= 0) throw std::runtime_error("FakeBox: send: " + std::string(std::strerror(errno)));
      done += static_cast<std::size_t>(n);
    }
  }
  /// The next @p count frames the bridge sent (fewer if @p timeout passes).
  std::vector<std::string> ReadFrames(std::size_t count, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (frames_.size() < count && std::chrono::steady_clock::now() < deadline) {
      pollfd p{connection_, POLLIN, 0};
      if (poll(&p, 1, 100) != 1) continue;
      char buffer[65536];
      const ssize_t n = read(connection_, buffer, sizeof buffer);
      if (n <= 0) break;
      for (std::string& f : framer_.Feed(std::string_view(buffer, static_cast<std::size_t>(n)))) {
        frames_.push_back(std::move(f));
      }
    }
    const std::size_t n = std::min(count, frames_.size());
    std::vector<std::string> out(frames_.begin(), frames_.begin() + static_cast<long>(n));
    frames_.erase(frames_.begin(), frames_.begin() + static_cast<long>(n));
    return out;
  }
  void CloseConnection() {
    if (connection_ >= 0) close(connection_);
    connection_ = -1;
    framer_.Reset();
    frames_.clear();
  }

 private:
  int listener_ = -1;
  int connection_ = -1;
  int port_ = 0;
  refbox::NulFramer framer_;
  std::deque<std::string> frames_;
};

std::string Frame(const std::string& command, const std::string& target = "", int robot = 0) {
  return R"({"command":")" + command + R"(","targetTeam":")" + target + R"(","robotID":)" +
         std::to_string(robot) + "}" + '\0';
}

std::vector<std::string> BridgeArgs(int domain, const std::string& box) {
  return {testing::BinPath("petrel-refbox"),
          "--domain",
          std::to_string(domain),
          "--bridge",
          box,
          "--team-address",
          "cyan=224.16.32.201",
          "--team-address",
          "magenta=224.16.32.202"};
}

// A robot hearing the referee, and the bridge's box.
struct Relay {
  explicit Relay(int domain)
      : robot(comms::Participant::Create(Config(domain))),
        reader(robot->CreateReader<wisdom::RefereeCommand>()) {}

  // Matching is done once a command came through: before that, the bridge's
  // writer may not know this reader yet (and a transient-local late joiner
  // gets only the newest command). STOPs until one arrives, then a WELCOME
  // behind the STOPs still on their way: what follows it is only what the
  // test sends.
  void Prime(FakeBox* box) {
    std::vector<wisdom::RefereeCommand> got;
    const auto deadline = std::chrono::steady_clock::now() + 30s;
    while (got.empty() && std::chrono::steady_clock::now() < deadline) {
      box->Send(Frame("STOP"));
      if (reader->WaitForData(1s)) reader->Take(&got);
    }
    ASSERT_FALSE(got.empty()) << "no command came through";
    box->Send(Frame("WELCOME"));
    for (;;) {
      auto c = Next();
      ASSERT_TRUE(c.has_value()) << "WELCOME did not come through";
      if (c->command == wisdom::RefereeCommandKind::kWelcome) break;
      ASSERT_EQ(c->command, wisdom::RefereeCommandKind::kStop);
    }
  }
  std::optional<wisdom::RefereeCommand> Next() {
    const auto deadline = std::chrono::steady_clock::now() + 30s;
    while (pending.empty() && std::chrono::steady_clock::now() < deadline) {
      if (reader->WaitForData(1s)) reader->Take(&pending);
    }
    if (pending.empty()) return std::nullopt;
    const wisdom::RefereeCommand c = pending.front();
    pending.erase(pending.begin());
    return c;
  }
  // Sends @p frame and expects @p kind next on the bus.
  void Expect(FakeBox* box, const std::string& frame, wisdom::RefereeCommandKind kind) {
    box->Send(frame);
    const auto c = Next();
    ASSERT_TRUE(c.has_value()) << refbox::Excerpt(frame);
    EXPECT_EQ(c->command, kind) << refbox::Excerpt(frame);
  }

  std::unique_ptr<comms::Participant> robot;
  std::unique_ptr<comms::Reader<wisdom::RefereeCommand>> reader;
  std::vector<wisdom::RefereeCommand> pending;
};

TEST(RefBoxBridgeTest, RelaysEveryCommandWithItsTeamAndRobot) {
  FakeBox box;
  Relay relay(domains::kRefboxBridge);
  testing::Subprocess bridge(BridgeArgs(domains::kRefboxBridge, box.address()));
  ASSERT_TRUE(box.Accept(30s));
  ASSERT_TRUE(bridge.WaitForLine("connected", 30s));
  relay.Prime(&box);
  // One at a time: the referee writer keeps the newest command only (the game
  // state), so a burst may reach a reader as its last command.
  for (int i = 0; i < wisdom::kNumRefereeCommands; ++i) {
    const auto kind = static_cast<wisdom::RefereeCommandKind>(i);
    const bool cyan = i % 3 == 0, magenta = i % 3 == 1;
    box.Send(Frame(wisdom::RefereeCommandName(kind),
                   cyan      ? "224.16.32.201"
                   : magenta ? "224.16.32.202"
                             : "",
                   10 + i));
    const auto c = relay.Next();
    ASSERT_TRUE(c.has_value()) << wisdom::RefereeCommandName(kind);
    EXPECT_EQ(c->command, kind);
    EXPECT_EQ(c->target_team, cyan ? "cyan" : magenta ? "magenta" : "");
    EXPECT_EQ(c->robot, wisdom::RefereeCommandNamesRobot(kind) ? 10 + i : -1)
        << wisdom::RefereeCommandName(kind);
  }
}

// The bridge's resident memory [kB] (VmRSS of /proc/PID/status).
long ResidentKb(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

TEST(RefBoxBridgeTest, SurvivesEveryBadFrameAndReportsEachOnce) {
  FakeBox box;
  Relay relay(domains::kRefboxBadFrames);
  testing::Subprocess bridge(BridgeArgs(domains::kRefboxBadFrames, box.address()));
  ASSERT_TRUE(box.Accept(30s));
  ASSERT_TRUE(bridge.WaitForLine("connected", 30s));
  relay.Prime(&box);
  using K = wisdom::RefereeCommandKind;
  const std::vector<std::pair<std::string, std::string>> bad = {
      // Both ended the bridge (exit 2) before: CommsError escaped the catch.
      {Frame("SUBSTITUTION", "224.16.32.201", 40000), "robotID 40000 is outside -1..32767"},
      {Frame("YELLOW_CARD", "", -5), "robotID -5 is outside"},
      {Frame("KICKOFF", std::string(40, 'x')), "is 40 characters and no --team-address maps it"},
      {std::string("\x01\xff garbage\n", 11) + '\0', "not JSON"},
      {std::string(R"({"command":"START")") + '\0', "not JSON"},
      {std::string(R"({"command":"NAP"})") + '\0', "unknown command 'NAP'"},
      {std::string(R"(["STOP"])") + '\0', "a JSON array"},
      {std::string(R"({"type":"keepalive"})") + '\0', "no \"command\" string"},
  };
  for (const auto& [frame, what] : bad) {
    box.Send(frame);
    const auto line = bridge.WaitForLine("bad-frame", 30s);
    ASSERT_TRUE(line.has_value()) << refbox::Excerpt(frame);
    EXPECT_THAT(nlohmann::json::parse(*line)["error"].get<std::string>(), HasSubstr(what));
    relay.Expect(&box, Frame("FREEKICK", "224.16.32.202"), K::kFreeKick);  // still relaying
  }
  // A bare NUL is a keep-alive: no report, nothing on the bus.
  box.Send(std::string(1, '\0'));
  relay.Expect(&box, Frame("CORNER"), K::kCorner);

  // A 10 MB frame: reported once, dropped up to its NUL, memory stays put.
  const long before = ResidentKb(bridge.pid());
  ASSERT_GT(before, 0);
  const std::string chunk(1 << 20, 'x');
  box.Send(R"({"command":"STOP","pad":")");
  for (int i = 0; i < 10; ++i) box.Send(chunk);
  const long during = ResidentKb(bridge.pid());
  box.Send(std::string("\"}") + '\0');
  const auto big = bridge.WaitForLine("bad-frame", 30s);
  ASSERT_TRUE(big.has_value());
  EXPECT_THAT(*big, HasSubstr("passed 65536 bytes"));
  relay.Expect(&box, Frame("GOAL", "224.16.32.201"), K::kGoal);
  const long after = ResidentKb(bridge.pid());
  EXPECT_LT(std::max(during, after) - before, 4 * 1024);
  std::cout << "VmRSS of the bridge: " << before << " kB before the 10 MB frame, " << during
            << " kB in it, " << after << " kB after\n";
  // Exactly one report per bad frame: none came with the good ones.
  int reports = 0;
  for (const std::string& l : bridge.lines()) reports += l.find("bad-frame") != std::string::npos;
  EXPECT_EQ(reports, static_cast<int>(bad.size()) + 1);
  EXPECT_FALSE(bridge.Wait(0ms).has_value()) << "the bridge ended";

  // A box that sends only garbage: the first 20 bad frames of a connection are
  // reported one by one, the rest counted and said when it ends.
  std::string garbage;
  for (int i = 0; i < 25; ++i) garbage += "garbage " + std::to_string(i) + '\0';
  box.Send(garbage);
  relay.Expect(&box, Frame("PARK"), K::kPark);
  box.CloseConnection();
  const auto summary = bridge.WaitForLine("\"session\"", 30s);
  ASSERT_TRUE(summary.has_value());
  const nlohmann::json j = nlohmann::json::parse(*summary);
  EXPECT_EQ(j["bad_frames"], bad.size() + 1 + 25);
  EXPECT_EQ(j["bad_frames_unreported"], bad.size() + 1 + 25 - 20);
  reports = 0;
  for (const std::string& l : bridge.lines()) reports += l.find("bad-frame") != std::string::npos;
  EXPECT_EQ(reports, 20);
}

TEST(RefBoxBridgeTest, ReconnectsWhenTheBoxGoesAwayAndComesBack) {
  auto box = std::make_unique<FakeBox>();
  const int port = box->port();
  Relay relay(domains::kRefboxReconnect);
  // By name: localhost resolves from /etc/hosts (getaddrinfo).
  testing::Subprocess bridge(
      BridgeArgs(domains::kRefboxReconnect, "localhost:" + std::to_string(port)));
  ASSERT_TRUE(box->Accept(30s));
  ASSERT_TRUE(bridge.WaitForLine("connected", 30s));
  relay.Prime(box.get());

  // A frame without its NUL, then the box drops the connection: the piece is
  // forgotten, the bridge connects again and the next connection starts clean.
  box->Send(R"({"command":"START")");
  box->CloseConnection();
  ASSERT_TRUE(bridge.WaitForLine("disconnected", 30s));
  ASSERT_TRUE(box->Accept(30s));
  ASSERT_TRUE(bridge.WaitForLine("connected", 30s));
  relay.Expect(box.get(), Frame("DROP_BALL"), wisdom::RefereeCommandKind::kDropBall);

  // The box goes away altogether (nobody listens on the port) and comes back
  // on the same port: one report of the outage, not one per retry.
  box.reset();
  ASSERT_TRUE(bridge.WaitForLine("disconnected", 30s));
  EXPECT_FALSE(bridge.WaitForLine("unreachable", 2500ms).has_value())
      << "an outage is reported once";
  box = std::make_unique<FakeBox>(port);
  ASSERT_TRUE(box->Accept(30s));  // back-off at most 8 s
  ASSERT_TRUE(bridge.WaitForLine("connected", 30s));
  relay.Expect(box.get(), Frame("THROWIN", "224.16.32.202"), wisdom::RefereeCommandKind::kThrowIn);
  EXPECT_EQ(relay.pending.size(), 0u);
}

// Runs petrel-refbox with @p args; its exit code and everything it printed.
std::pair<int, std::string> RunRefbox(const std::vector<std::string>& args) {
  std::string command =
      testing::BinPath("petrel-refbox") + " --domain " + std::to_string(domains::kRefboxOptions);
  for (const std::string& a : args) command += " '" + a + "'";
  testing::Subprocess p({"/bin/sh", "-c", command + " 2>&1"});
  std::string out;
  while (auto line = p.ReadLine(30s)) out += *line + "\n";
  return {p.Wait(30s).value_or(-1), out};
}

TEST(RefBoxBridgeTest, BadOptionsSayWhatWasExpected) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--bridge", "h:abc"}, "--bridge 'h:abc': port 'abc' is not a number in 1..65535"},
      {{"--bridge", "127.0.0.1:70000"}, "port 70000 is outside 1..65535"},
      {{"--bridge", "127.0.0.1:0"}, "port 0 is outside 1..65535"},
      {{"--bridge", "127.0.0.1:"}, "the port is missing"},
      {{"--bridge", "127.0.0.1"}, "expected host:port"},
      {{"--bridge", ":28097"}, "the host is missing"},
      {{"--bridge", "127.0.0.1:28097", "--team-address", "cyan"}, "expected name=address"},
      {{"--bridge", "127.0.0.1:28097", "--team-address", "c=1", "--team-address", "m=1"},
       "already team c's"},
      {{"--bridge", "127.0.0.1:28097", "--uplink-team", std::string(32, 't')},
       "expected a team name of 1..31 characters"},
      {{"--bridge", "127.0.0.1:28097", "--no-relay"}, "--no-relay requires --uplink-team"},
      {{"--uplink-team", "cyan", "--command", "START"}, "--uplink-team requires --bridge"},
      {{}, "give --script, --bridge or --command"},
  };
  for (const auto& [args, what] : cases) {
    const auto [code, out] = RunRefbox(args);
    EXPECT_EQ(code, 2) << out;
    EXPECT_THAT(out, HasSubstr(what));
  }
}

// A robot's WorldInfo as the uplink test writes it.
wisdom::WorldInfo RobotInfo(int robot, int tick) {
  wisdom::WorldInfo w;
  w.team = "cyan";
  w.robot = robot;
  w.sequence = static_cast<std::uint64_t>(tick);
  w.stamp = wisdom::Time(std::chrono::milliseconds(100 * tick));
  w.pose = {-3.0 + robot, 0.5 * robot, 0.1 * robot};
  w.pose_covariance[0] = w.pose_covariance[4] = 0.01;
  w.target_pose = {1.0, -1.0 * robot, 0.0};
  w.velocity = {0.25, -0.5};
  w.angular_velocity = 0.125;
  w.battery_level = robot == 2 ? wisdom::kBatteryUnknown : 90.0 - robot;
  w.has_ball = robot == 1;
  w.role = robot == 1 ? "RoleAttacker" : "RoleSupporter";
  w.behavior = robot == 1 ? "BehaviorBaseAttack" : "";
  w.ball = {true, {2.0, 1.0}, {0.5, 0.0}, 0.9, std::chrono::milliseconds(0)};
  w.obstacles = {{{4.0, 4.0}, {0.0, 0.0}, 0.25, 0.5 + 0.1 * robot}};
  return w;
}

TEST(RefBoxBridgeTest, UplinksTheTeamsWorldStateValidAgainstTheSchema) {
  FakeBox box;
  auto team = comms::Participant::Create(Config(domains::kRefboxUplink));
  auto writer = team->CreateWriter<wisdom::WorldInfo>();
  std::vector<std::string> args = BridgeArgs(domains::kRefboxUplink, box.address());
  args.insert(args.end(), {"--uplink-team", "cyan", "--no-relay"});
  testing::Subprocess bridge(args);
  ASSERT_TRUE(box.Accept(30s));
  ASSERT_TRUE(bridge.WaitForLine("connected", 30s));
  ASSERT_TRUE(writer->WaitForReaders(1, 30s));

  // Robots 1..3 report every 100 ms; robot 3 falls silent after a while.
  std::vector<nlohmann::json> frames;
  int tick = 0;
  bool three_gone = false;
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (std::chrono::steady_clock::now() < deadline && !three_gone) {
    ++tick;
    for (int robot = 1; robot <= 3; ++robot) {
      if (robot < 3 || tick <= 10) writer->Write(RobotInfo(robot, tick));
    }
    for (const std::string& f : box.ReadFrames(1, 100ms)) {
      frames.push_back(nlohmann::json::parse(f));
      three_gone = tick > 10 && frames.back()["robots"].size() == 2;
    }
  }
  ASSERT_TRUE(three_gone) << "robot 3 was never left out (" << frames.size() << " frames)";
  ASSERT_GE(frames.size(), 5u);

  // Every frame validates against the box's schema.
  const std::string dump = std::string(PETREL_BINARY_DIR) + "/refbox_test_worldstate.jsonl";
  {
    std::ofstream out(dump);
    for (const nlohmann::json& f : frames) out << f.dump() << "\n";
  }
  testing::Subprocess validator(
      {"python3", std::string(PETREL_SOURCE_DIR) + "/services/refbox/test/validate_worldstate.py",
       std::string(PETREL_SOURCE_DIR) + "/services/refbox/test/data/MSLWMD-schema.json", dump});
  const auto verdict = validator.ReadLine(60s);
  EXPECT_EQ(validator.Wait(60s), 0) << verdict.value_or("(nothing)");
  EXPECT_EQ(verdict.value_or(""), "valid " + std::to_string(frames.size()));

  // And says what the robots said. A frame with all three robots:
  const auto full = std::find_if(frames.begin(), frames.end(),
                                 [](const nlohmann::json& f) { return f["robots"].size() == 3; });
  ASSERT_NE(full, frames.end());
  const nlohmann::json& f = *full;
  EXPECT_EQ(f["type"], "worldstate");
  EXPECT_EQ(f["teamName"], "cyan");
  EXPECT_EQ(f["intention"], "RoleAttacker, RoleSupporter");
  for (int i = 0; i < 3; ++i) {
    const nlohmann::json& r = f["robots"][static_cast<std::size_t>(i)];
    const wisdom::WorldInfo w = RobotInfo(i + 1, 0);
    EXPECT_EQ(r["id"], i + 1);
    EXPECT_EQ(r["pose"], nlohmann::json({w.pose.x, w.pose.y, w.pose.theta}));
    EXPECT_EQ(r["targetPose"], nlohmann::json({w.target_pose.x, w.target_pose.y, 0.0}));
    EXPECT_EQ(r["velocity"], nlohmann::json({0.25, -0.5, 0.125}));
    EXPECT_EQ(r["ballEngaged"], i == 0 ? 1 : 0);
    EXPECT_EQ(r["intention"], i == 0 ? "BehaviorBaseAttack" : "RoleSupporter");
    EXPECT_EQ(r.contains("batteryLevel"), i != 1) << "unknown battery is left out";
    if (i != 1) {
      EXPECT_EQ(r["batteryLevel"], 89.0 - i);
    }
  }
  ASSERT_EQ(f["balls"].size(), 1u);
  EXPECT_NEAR(f["balls"][0]["position"][0].get<double>(), 2.0, 0.1);
  EXPECT_NEAR(f["balls"][0]["position"][1].get<double>(), 1.0, 1e-9);
  EXPECT_EQ(f["balls"][0]["position"][2], 0.0);
  // The three robots' one obstacle, merged; the most confident kept.
  ASSERT_EQ(f["obstacles"].size(), 1u);
  EXPECT_DOUBLE_EQ(f["obstacles"][0]["confidence"].get<double>(), 0.8);
  EXPECT_LE(f["ageMs"].get<double>(), 1000.0);
  // With --no-relay nothing of the box goes on the bus, and it still reads it.
  box.Send(Frame("START"));
  EXPECT_TRUE(bridge.WaitForLine("received", 30s).has_value());
}

}  // namespace
}  // namespace petrel::services
