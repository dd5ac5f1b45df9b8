// petrel-board-emulator as a child process, driven through its two
// pseudo-terminals by atlas's real host drivers (SerialMotorBoard,
// SerialKickerBoard), as petrel-robot's real mode drives the boards. Real
// time, real ptys between processes: tolerances are generous and every wait is
// for an event with a timeout.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "petrel/atlas/odometry.h"
#include "petrel/atlas/omni_kinematics.h"
#include "petrel/atlas/serial_boards.h"
#include "petrel/atlas/serial_port.h"
#include "petrel/atlas/serial_protocol.h"
#include "petrel/testing/subprocess.h"

namespace petrel::atlas {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

constexpr double kTicksPerRad = 42000.0 / (2.0 * 3.14159265358979323846);

double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The emulator and its log. Lines are read as they come (a test that stops
// reading would stall the emulator on a full pipe).
class Emulator {
 public:
  explicit Emulator(std::vector<std::string> args) : proc_(Argv(std::move(args))) {
    const auto line = proc_.WaitForLine("\"ready\"", milliseconds(10000));
    if (!line) throw std::runtime_error("petrel-board-emulator did not print its ready line");
    ready_ = json::parse(*line);
  }
  const std::string motor() const { return ready_.at("motor"); }
  const std::string kicker() const { return ready_.at("kicker"); }
  testing::Subprocess& proc() { return proc_; }

  // Reads every line available now.
  void Drain() {
    while (auto line = proc_.ReadLine(milliseconds(0))) Add(*line);
  }
  // Waits for an event of @p kind (after those already seen) for which @p match holds.
  std::optional<json> WaitFor(const std::string& kind, milliseconds timeout,
                              const std::function<bool(const json&)>& match = nullptr) {
    const auto deadline = Clock::now() + timeout;
    for (;;) {
      for (; scanned_ < events_.size(); ++scanned_) {
        const json& e = events_[scanned_];
        if (e.at("event") == kind && (!match || match(e))) return events_[scanned_++];
      }
      const auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now());
      if (left.count() <= 0) return std::nullopt;
      const auto line = proc_.ReadLine(left);
      if (!line) return std::nullopt;
      Add(*line);
    }
  }
  std::vector<json> Of(const std::string& kind) {
    Drain();
    std::vector<json> out;
    for (const json& e : events_) {
      if (e.at("event") == kind) out.push_back(e);
    }
    return out;
  }

 private:
  static std::vector<std::string> Argv(std::vector<std::string> args) {
    args.insert(args.begin(), testing::BinPath("petrel-board-emulator"));
    return args;
  }
  void Add(const std::string& line) {
    json e = json::parse(line, nullptr, false);
    ASSERT_FALSE(e.is_discarded()) << "not a JSON line: " << line;
    events_.push_back(std::move(e));
  }

  testing::Subprocess proc_;
  json ready_;
  std::vector<json> events_;
  std::size_t scanned_ = 0;
};

// What the host read from the motor board.
struct Readings {
  std::vector<EncoderSample> encoders;
  std::vector<GyroSample> gyro;
  void Read(SerialMotorBoard* board) {
    board->ReadEncoders(&encoders);
    board->ReadGyro(&gyro);
  }
};

// Commands @p wheels at 50 Hz for @p seconds, as a control loop would, reading
// the board meanwhile. Returns how many commands were sent.
int Drive(SerialMotorBoard* board, Emulator* emulator, const std::array<double, 3>& wheels,
          double seconds, Readings* readings) {
  const auto start = Clock::now();
  auto next = start;
  int sent = 0;
  while (Since(start) < seconds) {
    if (Clock::now() >= next) {
      board->SetWheelVelocities(wheels, wisdom::SteadyClock::Instance().Now());
      ++sent;
      next += milliseconds(20);
    }
    const auto left = std::chrono::duration_cast<milliseconds>(next - Clock::now());
    board->WaitAndPoll(
        std::max(milliseconds(1), left));  // the period of the loop, not a test pause
    readings->Read(board);
    emulator->Drain();
  }
  return sent;
}

// Encoder rate [ticks/s] of wheel @p i over the samples stamped in [from, to].
double TickRate(const std::vector<EncoderSample>& s, std::size_t i, wisdom::Time from,
                wisdom::Time to) {
  const EncoderSample* a = nullptr;
  const EncoderSample* b = nullptr;
  for (const EncoderSample& e : s) {
    if (e.stamp < from || e.stamp > to) continue;
    if (!a) a = &e;
    b = &e;
  }
  if (!a || a == b) return std::nan("");
  return static_cast<double>(b->ticks[i] - a->ticks[i]) / wisdom::ToSeconds(b->stamp - a->stamp);
}

TEST(BoardEmulatorProcessTest, EncodersFollowTheCommandedSpeedsAndTheWatchdogStopsThem) {
  Emulator emulator({"--start-pose", "1,-2,0.5", "--for", "60"});
  const wisdom::Clock& clock = wisdom::SteadyClock::Instance();
  SerialMotorBoard host(emulator.motor(), 115200, clock);
  const std::array<double, 3> wheels{6.0, -4.0, 2.0};
  Readings r;
  const wisdom::Time t0 = clock.Now();
  const int sent = Drive(&host, &emulator, wheels, 2.0, &r);
  const wisdom::Time t_last = clock.Now();

  // Stop commanding: the board's watchdog stops the wheels 0.5 s later.
  const auto stop = emulator.WaitFor("watchdog", milliseconds(5000));
  ASSERT_TRUE(stop) << "no watchdog line within 5 s of the last command";
  const wisdom::Time t_stop_seen = clock.Now();
  const auto after = Clock::now();
  while (Since(after) < 0.4) {  // frames after the stop: the counts stand still
    host.WaitAndPoll(milliseconds(50));
    r.Read(&host);
  }
  r.Read(&host);
  ASSERT_GT(r.encoders.size(), 200u);  // ~2.9 s at 100 Hz
  EXPECT_TRUE(host.errors().empty()) << host.errors().front();

  // While driven, each counter advances at the commanded speed (4 x 500 CPR x 21:1 per turn).
  for (std::size_t i = 0; i < 3; ++i) {
    SCOPED_TRACE(::testing::Message() << "wheel " << i);
    const double rate = TickRate(r.encoders, i, t0 + wisdom::Seconds(0.3), t_last);
    EXPECT_NEAR(rate, wheels[i] * kTicksPerRad, 0.03 * std::abs(wheels[i]) * kTicksPerRad);
  }
  // The gyro reads the yaw rate of those wheel speeds by the omni kinematics.
  const double wz = OmniKinematics().TwistFromWheels({wheels[0], wheels[1], wheels[2]}).wz;
  int driven = 0;
  for (const GyroSample& g : r.gyro) {
    if (g.stamp < t0 + wisdom::Seconds(0.1) || g.stamp > t_last) continue;
    ++driven;
    EXPECT_NEAR(g.rate_rad_s, wz, 0.002);
  }
  EXPECT_GT(driven, 100);

  // The log: every command, in order, with its set points.
  const auto lines = emulator.Of("wheels");
  ASSERT_EQ(static_cast<int>(lines.size()), sent);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    EXPECT_EQ(lines[k]["seq"], k + 1);
    EXPECT_EQ(lines[k]["wheel_rad_s"], json::array({6.0, -4.0, 2.0}));
  }
  // The watchdog fired 0.5 s (board time) after the last command arrived.
  const double t_first = lines.front()["t_s"], t_final = lines.back()["t_s"];
  EXPECT_NEAR(stop->at("t_s").get<double>() - t_final, 0.5, 0.005);
  EXPECT_EQ(emulator.Of("watchdog").size(), 1u);  // reported once

  // Total counts: the integral of the set points from the first command to the stop.
  const double driven_s = stop->at("t_s").get<double>() - t_first;
  const EncoderSample& first = r.encoders.front();
  const EncoderSample& last = r.encoders.back();
  for (std::size_t i = 0; i < 3; ++i) {
    SCOPED_TRACE(::testing::Message() << "wheel " << i);
    const double expected = wheels[i] * driven_s * kTicksPerRad;
    EXPECT_NEAR(static_cast<double>(last.ticks[i] - first.ticks[i]), expected,
                0.01 * std::abs(expected));
    // ... and nothing moved after the stop.
    for (const EncoderSample& e : r.encoders) {
      if (e.stamp > t_stop_seen + wisdom::Seconds(0.05)) {
        EXPECT_EQ(e.ticks[i], last.ticks[i]);
      }
    }
  }
  for (const GyroSample& g : r.gyro) {
    if (g.stamp > t_stop_seen + wisdom::Seconds(0.05)) {
      EXPECT_EQ(g.rate_rad_s, 0.0);
    }
  }
  // The emulated body moved from --start-pose by the twist of the wheels.
  const BodyTwist v = OmniKinematics().TwistFromWheels({wheels[0], wheels[1], wheels[2]});
  const json& pose = stop->at("pose");
  EXPECT_NEAR(pose[2].get<double>(), wisdom::WrapAngle(0.5 + v.wz * driven_s), 0.01);
  const double moved = std::hypot(pose[0].get<double>() - 1.0, pose[1].get<double>() + 2.0);
  // A constant twist is an arc: chord = 2 |v| sin(wz t / 2) / wz.
  const double chord =
      2.0 * std::hypot(v.vx, v.vy) * std::abs(std::sin(v.wz * driven_s / 2) / v.wz);
  EXPECT_NEAR(moved, chord, 0.01);
}

TEST(BoardEmulatorProcessTest, HostOdometryFollowsTheEmulatedBody) {
  Emulator emulator({"--start-pose", "-3,1,0", "--quiet-wheels", "--for", "60"});
  const wisdom::Clock& clock = wisdom::SteadyClock::Instance();
  SerialMotorBoard host(emulator.motor(), 115200, clock);
  const OmniKinematics kinematics;
  const Eigen::Vector3d w = kinematics.WheelSpeeds({0.6, 0.2, 0.8});
  Readings r;
  const int sent = Drive(&host, &emulator, {w[0], w[1], w[2]}, 1.5, &r);
  Drive(&host, &emulator, {0.0, 0.0, 0.0}, 0.3, &r);  // stop, and read what follows
  ASSERT_GT(sent, 50);

  Odometry odometry;
  odometry.SetPose({-3.0, 1.0, 0.0});
  std::vector<OdometryIncrement> increments;
  odometry.Update(r.gyro, r.encoders, &increments);
  // --quiet-wheels: the start and the stop only; the stop's line has the final pose.
  const auto lines = emulator.Of("wheels");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1]["seq"], sent + 1);
  EXPECT_EQ(lines[1]["wheel_rad_s"], json::array({0.0, 0.0, 0.0}));
  const json& body = lines[1]["pose"];
  EXPECT_NEAR(odometry.pose().x, body[0].get<double>(), 0.03);
  EXPECT_NEAR(odometry.pose().y, body[1].get<double>(), 0.03);
  EXPECT_NEAR(wisdom::WrapAngle(odometry.pose().theta - body[2].get<double>()), 0.0, 0.03);
  // It went somewhere: about 1 m along an arc.
  EXPECT_GT(std::hypot(body[0].get<double>() + 3.0, body[1].get<double>() - 1.0), 0.7);
}

TEST(BoardEmulatorProcessTest, PingIsAnsweredWithPongOnBothBoards) {
  Emulator emulator({"--firmware-version", "3", "--for", "60"});
  SerialMotorBoard motor(emulator.motor(), 115200, wisdom::SteadyClock::Instance());
  motor.Ping();
  for (int i = 0; i < 100 && motor.pongs() < 1; ++i) motor.WaitAndPoll(milliseconds(20));
  EXPECT_EQ(motor.pongs(), 1);

  // SerialKickerBoard has no Ping: the bytes by hand, and the version checked.
  SerialPort kicker(emulator.kicker(), 115200);
  kicker.Write(serial::Encode(serial::PackPing(77)));
  serial::FrameParser parser;
  std::vector<serial::Frame> frames;
  std::vector<std::uint8_t> rx;
  for (int i = 0; i < 100 && frames.empty(); ++i) {
    kicker.WaitReadable(milliseconds(20));
    rx.clear();
    kicker.ReadAvailable(&rx);
    parser.Feed(rx.data(), rx.size(), &frames);
  }
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].type, serial::FrameType::kPong);
  EXPECT_EQ(frames[0].payload, (std::vector<std::uint8_t>{77, 0, 3}));

  EXPECT_TRUE(emulator.WaitFor("ping", milliseconds(2000),
                               [](const json& e) { return e["board"] == "motor"; }));
  const auto ping = emulator.WaitFor("ping", milliseconds(2000));  // the kicker's, after
  ASSERT_TRUE(ping);
  EXPECT_EQ((*ping)["board"], "kicker");
  EXPECT_EQ((*ping)["seq"], 77);
}

TEST(BoardEmulatorProcessTest, KickerAcksAndRefusesKicksWhileRecharging) {
  Emulator emulator({"--kick-recharge-ms", "400", "--for", "60"});
  SerialKickerBoard kicker(emulator.kicker(), 115200);
  auto next_ack = [&]() -> std::optional<serial::Ack> {
    for (int i = 0; i < 100; ++i) {
      auto acks = kicker.TakeAcks();
      if (!acks.empty()) {
        EXPECT_EQ(acks.size(), 1u);
        return acks.front();
      }
      kicker.WaitAndPoll(milliseconds(20));
    }
    return std::nullopt;
  };
  kicker.SetBallHandler(true, 12.0, wisdom::Time{0});
  auto ack = next_ack();
  ASSERT_TRUE(ack);
  EXPECT_EQ(ack->command_type, 0x03);
  EXPECT_EQ(ack->status, serial::Ack::Status::kApplied);

  kicker.Kick(0.8, 0.0, wisdom::Time{0});
  ack = next_ack();
  ASSERT_TRUE(ack);
  EXPECT_EQ(ack->status, serial::Ack::Status::kApplied);
  const auto kicked = Clock::now();
  kicker.Kick(0.8, 0.0, wisdom::Time{0});  // at once: the capacitors are still charging
  ack = next_ack();
  ASSERT_TRUE(ack);
  EXPECT_EQ(ack->command_type, 0x02);
  EXPECT_EQ(ack->status, serial::Ack::Status::kCharging);

  // The host tries again now and then, as it does on a robot, until one is applied.
  double recharged_after = 0.0;
  while (Since(kicked) < 3.0) {
    kicker.WaitAndPoll(milliseconds(50));  // the retry interval of the host
    kicker.Kick(0.8, 0.0, wisdom::Time{0});
    ack = next_ack();
    ASSERT_TRUE(ack);
    if (ack->status == serial::Ack::Status::kApplied) {
      recharged_after = Since(kicked);
      break;
    }
  }
  EXPECT_GE(recharged_after, 0.4);
  EXPECT_LT(recharged_after, 1.5);
  EXPECT_TRUE(kicker.errors().empty());

  const auto handler = emulator.WaitFor("ball_handler", milliseconds(2000));
  ASSERT_TRUE(handler);
  EXPECT_EQ((*handler)["engaged"], true);
  EXPECT_EQ((*handler)["drum_rad_s"], 12.0);
  const auto kicks = emulator.Of("kick");
  ASSERT_GE(kicks.size(), 3u);
  EXPECT_EQ(kicks.front()["status"], "applied");
  EXPECT_EQ(kicks[1]["status"], "charging");
  EXPECT_EQ(kicks.back()["status"], "applied");
  EXPECT_EQ(kicks.front()["strength"], 0.8);
}

TEST(BoardEmulatorProcessTest, WrongFramesGetAnErrorFrameAndGarbageIsLogged) {
  Emulator emulator({"--for", "60"});
  SerialPort motor(emulator.motor(), 115200);
  motor.Write(serial::Encode(serial::Pack(serial::KickCommand{5, 1.0, 0.0})));  // not for it
  motor.Write({0x00, 0x13, 0x37});
  motor.Write(serial::Encode(serial::PackPing(6)));
  serial::FrameParser parser;
  std::vector<serial::Frame> frames;
  std::vector<std::uint8_t> rx;
  std::optional<serial::Frame> error, pong;
  for (int i = 0; i < 100 && !(error && pong); ++i) {
    motor.WaitReadable(milliseconds(20));
    rx.clear();
    motor.ReadAvailable(&rx);
    frames.clear();
    parser.Feed(rx.data(), rx.size(), &frames);
    for (const serial::Frame& f : frames) {  // between the ODOMETRY stream
      if (f.type == serial::FrameType::kError) error = f;
      if (f.type == serial::FrameType::kPong) pong = f;
    }
  }
  ASSERT_TRUE(error);
  EXPECT_EQ(std::string(error->payload.begin() + 1, error->payload.end()),
            "KICK is not a motor board command");
  ASSERT_TRUE(pong);  // the board carried on
  EXPECT_TRUE(parser.TakeErrors().empty());

  // The kicker board's host driver reports the ERROR frame among its errors.
  SerialKickerBoard kicker(emulator.kicker(), 115200);
  SerialPort kicker_raw(emulator.kicker(), 115200);
  kicker_raw.Write(serial::Encode(serial::Pack(serial::SetWheelSpeeds{1, {1.0, 1.0, 1.0}})));
  for (int i = 0; i < 100 && kicker.errors().empty(); ++i) kicker.WaitAndPoll(milliseconds(20));
  ASSERT_EQ(kicker.errors().size(), 1u);
  EXPECT_THAT(kicker.errors()[0], HasSubstr("SET_WHEEL_SPEEDS is not a kicker board command"));

  const auto wrong = emulator.WaitFor("protocol_error", milliseconds(2000));
  ASSERT_TRUE(wrong);
  EXPECT_EQ((*wrong)["board"], "motor");
  EXPECT_EQ((*wrong)["error_frame"], true);
  const auto garbage = emulator.WaitFor("protocol_error", milliseconds(2000));
  ASSERT_TRUE(garbage);
  EXPECT_THAT((*garbage)["error"].get<std::string>(), HasSubstr("skipped 3 bytes"));
  EXPECT_EQ((*garbage)["error_frame"], false);
  const auto other = emulator.WaitFor("protocol_error", milliseconds(2000));
  ASSERT_TRUE(other);
  EXPECT_EQ((*other)["board"], "kicker");
}

TEST(BoardEmulatorProcessTest, LinksNameThePortsAndSigtermEndsCleanly) {
  const std::string dir =
      ::testing::TempDir() + "petrel_emulator_links_" + std::to_string(getpid());
  Emulator emulator({"--link-dir", dir});
  char target[256] = {};
  ASSERT_GT(readlink((dir + "/motor").c_str(), target, sizeof target - 1), 0);
  EXPECT_EQ(std::string(target), emulator.motor());
  SerialMotorBoard motor(dir + "/motor", 115200, wisdom::SteadyClock::Instance());
  motor.Ping();
  for (int i = 0; i < 100 && motor.pongs() < 1; ++i) motor.WaitAndPoll(milliseconds(20));
  EXPECT_EQ(motor.pongs(), 1);
  SerialKickerBoard kicker(dir + "/kicker", 115200);
  kicker.Kick(0.5, 0.0, wisdom::Time{0});
  ASSERT_TRUE(emulator.WaitFor("kick", milliseconds(2000)));

  emulator.proc().Terminate(milliseconds(5000));
  EXPECT_EQ(emulator.proc().Wait(milliseconds(0)), 0);
  while (emulator.proc().ReadLine(milliseconds(2000))) {  // to the end of its output
  }
  const std::string last = emulator.proc().lines().back();
  const json summary = json::parse(last);
  EXPECT_EQ(summary["event"], "summary");
  EXPECT_EQ(summary["reason"], "SIGTERM");
  EXPECT_EQ(summary["motor"]["pings"], 1);
  EXPECT_EQ(summary["kicker"]["kicks"], 1);
  struct stat st {};
  EXPECT_NE(lstat((dir + "/motor").c_str(), &st), 0) << "the link outlived the emulator";
  EXPECT_NE(lstat((dir + "/kicker").c_str(), &st), 0);
  EXPECT_NE(lstat(dir.c_str(), &st), 0) << "the emulator made the directory: it removes it too";
}

// A control loop reading once per 20 ms gets two ODOMETRY frames (100 Hz) per
// read; both count (SerialMotorBoard stamps each from the board's time, and
// Odometry loses no motion at an equal stamp). Found by this test: the host's
// odometry saw half the distance, 0.59 m of the 1.18 m driven.
TEST(BoardEmulatorProcessTest, HostOdometryAtTheControlRateFollowsTheBody) {
  Emulator emulator({"--quiet-wheels", "--for", "60"});
  const wisdom::Clock& clock = wisdom::SteadyClock::Instance();
  SerialMotorBoard host(emulator.motor(), 115200, clock);
  const Eigen::Vector3d w = OmniKinematics().WheelSpeeds({0.6, 0.0, 0.0});
  Odometry odometry;
  std::vector<OdometryIncrement> increments;
  std::vector<EncoderSample> encoders;
  std::vector<GyroSample> gyro;
  auto next = Clock::now();
  for (int tick = 0; tick < 100; ++tick) {  // 2 s of a 50 Hz control loop, as RobotRuntime runs
    const bool last = tick == 99;
    host.SetWheelVelocities(
        last ? std::array<double, 3>{} : std::array<double, 3>{w[0], w[1], w[2]}, clock.Now());
    next += milliseconds(20);
    std::this_thread::sleep_until(next);  // the loop's period: it reads once per tick
    encoders.clear();
    gyro.clear();
    host.ReadEncoders(&encoders);
    host.ReadGyro(&gyro);
    odometry.Update(gyro, encoders, &increments);
    emulator.Drain();
  }
  const auto lines = emulator.Of("wheels");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NEAR(odometry.pose().x, lines.back()["pose"][0].get<double>(), 0.03);
}

// Runs the emulator through sh (for redirections); its exit code and output.
std::pair<std::optional<int>, std::vector<std::string>> RunShell(const std::string& args) {
  testing::Subprocess p(
      {"/bin/sh", "-c", "exec " + testing::BinPath("petrel-board-emulator") + " " + args});
  while (p.ReadLine(milliseconds(5000))) {
  }
  const auto code = p.Wait(milliseconds(5000));
  return {code, p.lines()};
}

TEST(BoardEmulatorProcessTest, EndsByItselfAfterForOrWhenStdinCloses) {
  auto [code, lines] = RunShell("--for 0.3");
  EXPECT_EQ(code, 0);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(json::parse(lines.back())["reason"], "for");
  std::tie(code, lines) = RunShell("--exit-on-stdin-eof < /dev/null");
  EXPECT_EQ(code, 0);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(json::parse(lines.back())["reason"], "stdin_eof");
}

TEST(BoardEmulatorProcessTest, BadOptionsAreNamedWithExitCode2) {
  const std::pair<std::string, std::string> cases[] = {
      {"--start-pose 1,2", "--start-pose '1,2': expected x,y,theta"},
      {"--odometry-hz abc", "--odometry-hz 'abc': expected a rate in Hz"},
      {"--odometry-hz 0", "--odometry-hz '0': expected a rate in Hz, > 0"},
      {"--firmware-version 300", "expected an integer in 0..255"},
      {"--kick-recharge-ms -5", "expected a time in milliseconds, >= 0"},
      {"--for x", "--for 'x': expected a time in seconds"},
      {"--bogus", "--bogus"},
  };
  for (const auto& [args, message] : cases) {
    SCOPED_TRACE(args);
    const auto [code, lines] = RunShell(args + " 2>&1");
    EXPECT_EQ(code, 2);
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_THAT(lines[0], HasSubstr(message));
  }
}

}  // namespace
}  // namespace petrel::atlas
