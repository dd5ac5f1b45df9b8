// petrel-robot's real mode end to end, without hardware: the robot process
// runs on its robot file (deploy/robots' form), its serial boards are
// petrel-board-emulator's pseudo-terminals (the emulator answers as the
// firmware does and integrates the wheel speeds it is sent), its camera is a
// video file rendered by the simulator's camera model (sim-camera-video), and
// the referee box (petrel-refbox) plays STOP, KICKOFF for its team, START and
// STOP over DDS. The wheel commands the emulator receives must follow the
// robot's nets: towards the ball after the kick-off, zero at STOP. Real
// processes and real time: every wait is for an event, with a timeout.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "petrel/testing/subprocess.h"

namespace petrel {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

constexpr int kDomain = 141;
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

TEST(RealRobotModeTest, TheNetsDriveTheBoardsOfARobotFile) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("petrel_real_robot_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string video = (dir / "camera.avi").string();
  {
    testing::Subprocess render(
        {testing::BinPath("sim-camera-video"), "--out", video, "--robot-pose",
         std::to_string(kStartX) + "," + std::to_string(kStartY) + ",0", "--ball",
         std::to_string(kBallX) + "," + std::to_string(kBallY), "--frames", "10", "--fps", "10"});
    ASSERT_EQ(render.Wait(milliseconds(60000)), 0) << "sim-camera-video failed";
  }
  const Clock::time_point start = Clock::now();
  Logs logs(start);
  testing::Subprocess emulator({testing::BinPath("petrel-board-emulator"), "--link-dir",
                                (dir / "boards").string(), "--start-pose",
                                std::to_string(kStartX) + "," + std::to_string(kStartY) + ",0",
                                "--quiet-wheels", "--battery-percent", "80"});
  logs.Watch("emulator", &emulator);
  ASSERT_TRUE(logs.WaitFor("emulator", milliseconds(10000),
                           [](const json& j) { return IsEvent(j, "ready"); }));

  const std::string config = (dir / "cyan-2.yaml").string();
  std::ofstream(config) << "team: cyan\nrobot: 2\nteam_size: 1\ngoalkeeper: -1\n"
                        << "start_pose: [" << kStartX << ", " << kStartY << ", 0.0]\n"
                        << "control_hz: 50\nreport_s: 0.5\n"
                        << "bus: {domain: " << kDomain << ", transport: loopback}\n"
                        << "devices:\n"
                        << "  motor_board: {port: " << (dir / "boards/motor").string() << "}\n"
                        << "  kicker_board: {port: " << (dir / "boards/kicker").string() << "}\n"
                        << "  gyro: motor_board\n"
                        << "  camera: {source: camera.avi, loop: true, fps: 10}\n";
  testing::Subprocess robot({testing::BinPath("petrel-robot"), "--config", config});
  logs.Watch("robot", &robot);
  ASSERT_TRUE(logs.WaitFor("robot", milliseconds(30000), [](const json& j) {
    return IsEvent(j, "ready");
  })) << "petrel-robot did not start on its robot file";

  // The referee: STOP, our kick-off, START; STOP once the robot has moved.
  const fs::path script = dir / "game.txt";
  std::ofstream(script) << "0.0 STOP\n1.0 KICKOFF cyan\n3.0 START\n";
  testing::Subprocess refbox({testing::BinPath("petrel-refbox"), "--domain",
                              std::to_string(kDomain), "--transport", "loopback", "--script",
                              script.string(), "--wait-for", "1", "--exit-when-done"});
  logs.Watch("refbox", &refbox);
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
  ASSERT_EQ(kill(robot.pid(), SIGTERM), 0);
  const std::optional<Event> summary = logs.WaitFor(
      "robot", milliseconds(10000), [](const json& j) { return IsEvent(j, "summary"); });
  ASSERT_TRUE(summary);
  const json& s = summary->line;
  EXPECT_EQ(s.at("mode"), "real");
  EXPECT_EQ(s.at("referee_commands"), 4);
  EXPECT_TRUE(s.at("action_failures").empty()) << s.dump();
  EXPECT_TRUE(s.at("role_s").contains("RoleAttacker")) << s.dump();
  EXPECT_GT(s.at("control_ticks").get<int>(), 100);
  EXPECT_EQ(robot.Wait(milliseconds(10000)), 0);
  emulator.Terminate();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace petrel
