// petrel-robot's real mode end to end, without hardware: the robot process
// runs on its robot file (deploy/robots' form), its serial boards are
// petrel-board-emulator's pseudo-terminals (the emulator answers as the
// firmware does and integrates the wheel speeds it is sent), its camera is a
// video file rendered by the simulator's camera model (sim-camera-video), and
// the referee box (petrel-refbox) plays STOP, KICKOFF for its team, START and
// STOP over DDS. The wheel commands the emulator receives must follow the
// robot's nets: towards the ball after the kick-off, zero at STOP. Real
// processes and real time: every wait is for an event, with a timeout.
//
// The second test is issue 15's "the robot goes on": a raw writer on the bus
// sends the robot samples that fail the checks on arrival (a teammate beyond
// the team, a NaN pose, an unknown commitment kind, an unknown referee
// command); the robot drops each, says each once on its log naming the writer,
// counts them, and still plays the referee's kick-off.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "petrel/comms/participant.h"
#include "petrel/comms/writer.h"
#include "petrel/testing/domains.h"
#include "petrel/testing/sample_messages.h"
#include "petrel/testing/subprocess.h"

namespace petrel {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

constexpr double kStartX = -1.5, kStartY = -0.5;  // the robot, facing +x
constexpr double kBallX = 0.0, kBallY = 0.0;      // the centre spot

// A line of a child's stdout, when the test read it.
struct Event {
  double t_s = 0.0;  // since the test started
  json line;
};

// Reads the lines of several children as they come, so none stalls on a full pipe.
class Logs {
 public:
  explicit Logs(Clock::time_point start) : start_(start) {}
  void Watch(const std::string& name, testing::Subprocess* child) { children_[name] = child; }
  // Reads until @p done holds for an event of @p name, or @p timeout.
  std::optional<Event> WaitFor(const std::string& name, milliseconds timeout,
                               const std::function<bool(const json&)>& done) {
    const auto deadline = Clock::now() + timeout;
    std::size_t& seen = scanned_[name];
    while (true) {
      std::vector<Event>& got = events_[name];
      for (; seen < got.size(); ++seen) {
        if (done(got[seen].line)) return got[seen++];
      }
      if (Clock::now() >= deadline) return std::nullopt;
      Poll(milliseconds(5));
    }
  }
  const std::vector<Event>& of(const std::string& name) { return events_[name]; }
  void Poll(milliseconds slice) {
    for (auto& [name, child] : children_) {
      while (auto text = child->ReadLine(slice)) {
        try {
          events_[name].push_back({Since(), json::parse(*text)});
        } catch (const json::exception&) {
          // not JSON: the child's own business
        }
        slice = milliseconds(0);
      }
    }
  }
  double Since() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  Clock::time_point start_;
  std::map<std::string, testing::Subprocess*> children_;
  std::map<std::string, std::vector<Event>> events_;
  std::map<std::string, std::size_t> scanned_;
};

bool IsEvent(const json& j, const std::string& kind) {
  return j.is_object() && j.value("event", "") == kind;
}
bool Moving(const json& wheels) {
  for (const json& w : wheels.at("wheel_rad_s")) {
    if (std::abs(w.get<double>()) > 1e-6) return true;
  }
  return false;
}

// The robot of a robot file on emulated boards, its camera a rendered video;
// its stderr (the participant's diagnostics among it) kept in a file.
class RealRobotModeTest : public ::testing::Test {
 protected:
  void TearDown() override {
    robot_.reset();
    if (emulator_) emulator_->Terminate();
    emulator_.reset();
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  // Starts the emulator and the robot (team cyan, robot 0, a team of 1) on
  // DDS domain @p domain; returns once both say they are ready.
  void StartRobot(int domain) {
    domain_ = domain;
    dir_ = fs::path(::testing::TempDir()) /
           ("petrel_real_robot_" + std::to_string(getpid()) + "_" + std::to_string(domain));
    fs::create_directories(dir_);
    const std::string video = (dir_ / "camera.avi").string();
    {
      testing::Subprocess render(
          {testing::BinPath("sim-camera-video"), "--out", video, "--robot-pose",
           std::to_string(kStartX) + "," + std::to_string(kStartY) + ",0", "--ball",
           std::to_string(kBallX) + "," + std::to_string(kBallY), "--frames", "10", "--fps", "10"});
      ASSERT_EQ(render.Wait(milliseconds(60000)), 0) << "sim-camera-video failed";
    }
    emulator_ = std::make_unique<testing::Subprocess>(std::vector<std::string>{
        testing::BinPath("petrel-board-emulator"), "--link-dir", (dir_ / "boards").string(),
        "--start-pose", std::to_string(kStartX) + "," + std::to_string(kStartY) + ",0",
        "--quiet-wheels", "--battery-percent", "80"});
    logs_.Watch("emulator", emulator_.get());
    ASSERT_TRUE(logs_.WaitFor("emulator", milliseconds(10000),
                              [](const json& j) { return IsEvent(j, "ready"); }));

    const std::string config = (dir_ / "cyan-0.yaml").string();
    std::ofstream(config) << "team: cyan\nrobot: 0\nteam_size: 1\ngoalkeeper: -1\n"
                          << "start_pose: [" << kStartX << ", " << kStartY << ", 0.0]\n"
                          << "control_hz: 50\nreport_s: 0.5\n"
                          << "bus: {domain: " << domain << ", transport: loopback}\n"
                          << "devices:\n"
                          << "  motor_board: {port: " << (dir_ / "boards/motor").string() << "}\n"
                          << "  kicker_board: {port: " << (dir_ / "boards/kicker").string() << "}\n"
                          << "  gyro: motor_board\n"
                          << "  camera: {source: camera.avi, loop: true, fps: 10}\n";
    robot_stderr_ = dir_ / "robot.stderr";
    robot_ = std::make_unique<testing::Subprocess>(std::vector<std::string>{
        "/bin/sh", "-c", "exec \"$0\" \"$@\" 2>\"" + robot_stderr_.string() + "\"",
        testing::BinPath("petrel-robot"), "--config", config});
    logs_.Watch("robot", robot_.get());
    ASSERT_TRUE(logs_.WaitFor("robot", milliseconds(30000), [](const json& j) {
      return IsEvent(j, "ready");
    })) << "petrel-robot did not start on its robot file";
  }

  // The referee box over DDS playing STOP, KICKOFF cyan, START (its lines
  // watched as "refbox").
  std::unique_ptr<testing::Subprocess> PlayKickOff() {
    const fs::path script = dir_ / "game.txt";
    std::ofstream(script) << "0.0 STOP\n1.0 KICKOFF cyan\n3.0 START\n";
    auto refbox = std::make_unique<testing::Subprocess>(std::vector<std::string>{
        testing::BinPath("petrel-refbox"), "--domain", std::to_string(domain_), "--transport",
        "loopback", "--script", script.string(), "--wait-for", "1", "--exit-when-done"});
    logs_.Watch("refbox", refbox.get());
    return refbox;
  }

  // The robot's stderr so far, line by line.
  std::vector<std::string> RobotStderr() const {
    std::vector<std::string> lines;
    std::ifstream in(robot_stderr_);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }

  // The robot's summary at SIGTERM (it exits 0).
  json StopRobot() {
    EXPECT_EQ(kill(robot_->pid(), SIGTERM), 0);
    const std::optional<Event> summary = logs_.WaitFor(
        "robot", milliseconds(10000), [](const json& j) { return IsEvent(j, "summary"); });
    EXPECT_TRUE(summary) << "no summary at SIGTERM";
    EXPECT_EQ(robot_->Wait(milliseconds(10000)), 0);
    return summary ? summary->line : json::object();
  }

  const Clock::time_point start_ = Clock::now();
  Logs logs_{start_};
  int domain_ = 0;
  fs::path dir_;
  fs::path robot_stderr_;
  std::unique_ptr<testing::Subprocess> emulator_;
  std::unique_ptr<testing::Subprocess> robot_;
};

TEST_F(RealRobotModeTest, TheNetsDriveTheBoardsOfARobotFile) {
  ASSERT_NO_FATAL_FAILURE(StartRobot(testing::domains::kRealRobot));
  const int kDomain = domain_;  // the test's own, for the commands below
  Logs& logs = logs_;

  // The referee: STOP, our kick-off, START; STOP once the robot has moved.
  const std::unique_ptr<testing::Subprocess> refbox = PlayKickOff();
  const auto sent = [](const std::string& command) {
    return [command](const json& j) {
      return IsEvent(j, "sent") && j.at("command").at("command") == command;
    };
  };
  const std::optional<Event> kickoff = logs.WaitFor("refbox", milliseconds(30000), sent("KICKOFF"));
  ASSERT_TRUE(kickoff) << "the referee box did not reach the robot";
  ASSERT_TRUE(logs.WaitFor("refbox", milliseconds(10000), sent("START")));

  // It drives towards the ball: the emulated body gets there by the wheel
  // speeds the robot commands.
  const auto far_enough = [](const json& j) {
    if (!IsEvent(j, "wheels")) return false;
    const json& p = j.at("pose");
    return std::hypot(p[0].get<double>() - kStartX, p[1].get<double>() - kStartY) > 0.4;
  };
  const std::optional<Event> moved = logs.WaitFor("emulator", milliseconds(20000), far_enough);
  ASSERT_TRUE(moved) << "the wheels did not take the robot 0.4 m in 20 s";
  // What the team (and the referee box's uplink) hears of it: the motor
  // board's battery, and where it is going.
  testing::Subprocess listen({testing::BinPath("petrel-bus"), "--domain", std::to_string(kDomain),
                              "--team", "cyan", "--robot", "9", "--transport", "loopback", "listen",
                              "--topic", "world_info", "--count", "1", "--timeout", "20"});
  const std::optional<std::string> heard = listen.WaitForLine("\"topic\"", milliseconds(30000));
  ASSERT_TRUE(heard) << "no WorldInfo of the robot on the bus";
  const json info = json::parse(*heard).at("sample");
  EXPECT_EQ(info.at("battery_level"), 80.0);
  // On its way to the ball: its navigation goal, not where it stands.
  const json& target = info.at("target_pose");
  const json& at = info.at("pose");
  EXPECT_GT(std::hypot(target[0].get<double>() - at[0].get<double>(),
                       target[1].get<double>() - at[1].get<double>()),
            0.01)
      << info.dump();
  const json& p = moved->line.at("pose");
  const double dx = p[0].get<double>() - kStartX, dy = p[1].get<double>() - kStartY;
  const double bx = kBallX - kStartX, by = kBallY - kStartY;
  EXPECT_GT((dx * bx + dy * by) / (std::hypot(dx, dy) * std::hypot(bx, by)), 0.7)
      << "it went to (" << p[0] << ", " << p[1] << "), not towards the ball";

  // STOP: the next wheel set point is zero, and it stays so.
  testing::Subprocess stop({testing::BinPath("petrel-refbox"), "--domain", std::to_string(kDomain),
                            "--transport", "loopback", "--command", "STOP", "--wait-for", "1",
                            "--exit-when-done"});
  logs.Watch("stop", &stop);
  const std::optional<Event> stop_sent = logs.WaitFor("stop", milliseconds(30000), sent("STOP"));
  ASSERT_TRUE(stop_sent);
  const std::optional<Event> halted =
      logs.WaitFor("emulator", milliseconds(5000),
                   [](const json& j) { return IsEvent(j, "wheels") && !Moving(j); });
  ASSERT_TRUE(halted) << "the wheels did not stop";
  EXPECT_LT(halted->t_s - stop_sent->t_s, 0.5);  // test-side timing: generous
  const double halted_at = halted->t_s;
  logs.Poll(milliseconds(1000));  // a second later...
  for (const Event& e : logs.of("emulator")) {
    if (e.t_s > halted_at && IsEvent(e.line, "wheels")) {
      EXPECT_FALSE(Moving(e.line)) << e.line.dump();
    }
  }
  EXPECT_FALSE(logs.WaitFor("emulator", milliseconds(0),
                            [](const json& j) { return IsEvent(j, "protocol_error"); }));

  // The robot's own account of the run, at SIGTERM.
  const json s = StopRobot();
  EXPECT_EQ(s.at("mode"), "real");
  EXPECT_EQ(s.at("referee_commands"), 4);
  EXPECT_EQ(s.at("samples_rejected"), 0);
  EXPECT_TRUE(s.at("action_failures").empty()) << s.dump();
  EXPECT_TRUE(s.at("role_s").contains("RoleAttacker")) << s.dump();
  EXPECT_GT(s.at("control_ticks").get<int>(), 100);
}

TEST_F(RealRobotModeTest, ItDropsBadSamplesFromTheBusSaysSoOnceAndPlaysOn) {
  ASSERT_NO_FATAL_FAILURE(StartRobot(testing::domains::kRealRobotBadSamples));
  // A participant that claims to be cyan's robot 7 (in a team of 1) and
  // writes with Petrel's own writers, which check only what fits the wire.
  comms::ParticipantConfig config;
  config.domain_id = domain_;
  config.transport = comms::Transport::kLoopback;
  config.team = "cyan";
  config.robot = 7;
  config.name = "bad-writer";
  config.log = [](const std::string&) {};
  auto raw = comms::Participant::Create(config);
  auto world = raw->CreateWriter<wisdom::WorldInfo>();
  auto commitments = raw->CreateWriter<wisdom::CommitmentMessage>();
  auto referee = raw->CreateWriter<wisdom::RefereeCommand>();
  ASSERT_TRUE(world->WaitForReaders(1, milliseconds(20000)));
  ASSERT_TRUE(commitments->WaitForReaders(1, milliseconds(20000)));
  ASSERT_TRUE(referee->WaitForReaders(1, milliseconds(20000)));

  wisdom::WorldInfo beyond_team = testing::SampleWorldInfo("cyan", 7);
  beyond_team.stamp = wisdom::Time(0);
  wisdom::WorldInfo nan_pose = testing::SampleWorldInfo("cyan", 0);  // as if the robot itself
  nan_pose.stamp = wisdom::Time(0);
  nan_pose.pose.x = std::numeric_limits<double>::quiet_NaN();
  wisdom::CommitmentMessage unknown_kind = testing::Sample<wisdom::CommitmentMessage>();
  unknown_kind.team = "cyan";
  unknown_kind.sender = 0;
  unknown_kind.requester = 0;
  unknown_kind.addressee = 0;
  unknown_kind.stamp = wisdom::Time(0);
  unknown_kind.kind = static_cast<wisdom::CommitmentKind>(9);
  wisdom::RefereeCommand unknown_command = testing::Sample<wisdom::RefereeCommand>();
  unknown_command.command = static_cast<wisdom::RefereeCommandKind>(40);

  // Each is sent until the robot's log names its flaw, then five times more:
  // still one line (best effort, a sample may be lost: what arrived is the
  // log's business, not the count's).
  const auto said = [this](const std::string& text) {
    int n = 0;
    for (const std::string& line : RobotStderr()) n += line.find(text) != std::string::npos;
    return n;
  };
  const auto send_until_said = [&](auto& writer, const auto& sample, const std::string& text) {
    const auto deadline = Clock::now() + milliseconds(20000);
    while (said(text) == 0 && Clock::now() < deadline) {
      writer.Write(sample);
      logs_.Poll(milliseconds(50));  // keeps the children's pipes drained while it waits
    }
    ASSERT_EQ(said(text), 1) << "the robot did not say '" << text << "' in 20 s";
    for (int i = 0; i < 5; ++i) {
      writer.Write(sample);
      logs_.Poll(milliseconds(20));
    }
  };
  send_until_said(*world, beyond_team, "WorldInfo.robot is 7, expected a robot of team cyan, 0..0");
  send_until_said(*world, nan_pose, "WorldInfo.pose is nan, expected a finite number");
  send_until_said(*commitments, unknown_kind, "CommitmentMessage.kind is 9, expected 0..5");
  send_until_said(*referee, unknown_command, "RefereeCommand.command is 40, expected 0..30");
  logs_.Poll(milliseconds(500));
  EXPECT_EQ(said("WorldInfo.robot is 7"), 1);
  EXPECT_EQ(said("WorldInfo.pose is nan"), 1);
  EXPECT_EQ(said("CommitmentMessage.kind is 9"), 1);
  EXPECT_EQ(said("RefereeCommand.command is 40"), 1);
  // Each line names the writer, the same participant on every topic.
  const std::vector<std::string> lines = RobotStderr();
  std::vector<std::string> drops;
  for (const std::string& line : lines) {
    if (line.find("dropped a sample from writer ") != std::string::npos) drops.push_back(line);
  }
  ASSERT_EQ(drops.size(), 4u) << ::testing::PrintToString(lines);
  const std::string guid_prefix = drops[0].substr(drops[0].find("writer ") + 7, 20);
  for (const std::string& line : drops) EXPECT_THAT(line, ::testing::HasSubstr(guid_prefix));

  // The robot plays on: the referee's kick-off still takes it to the ball.
  const std::unique_ptr<testing::Subprocess> refbox = PlayKickOff();
  ASSERT_TRUE(logs_.WaitFor("refbox", milliseconds(30000), [](const json& j) {
    return IsEvent(j, "sent") && j.at("command").at("command") == "START";
  }));
  const std::optional<Event> moved =
      logs_.WaitFor("emulator", milliseconds(20000), [](const json& j) {
        if (!IsEvent(j, "wheels")) return false;
        const json& p = j.at("pose");
        return std::hypot(p[0].get<double>() - kStartX, p[1].get<double>() - kStartY) > 0.4;
      });
  EXPECT_TRUE(moved) << "after the bad samples the wheels did not take the robot 0.4 m in 20 s";

  const json s = StopRobot();
  // The unknown command is not among them: at most the box's STOP, KICKOFF and
  // START. Its first command may come before the robot's reader has matched
  // the box's writer on a loaded machine (the box waits for the match on its
  // side only; volatile samples are not repaired for a reader not yet
  // matched): that happened once in CI and once beside it, at load average
  // about 11. The kick-off and START arrived, since the robot moved.
  EXPECT_LE(s.at("referee_commands").get<int>(), 3) << s.dump();
  EXPECT_GE(s.at("referee_commands").get<int>(), 2) << s.dump();
  EXPECT_GE(s.at("samples_rejected").get<int>(), 4) << s.dump();
}

}  // namespace
}  // namespace petrel
