// Tests for tools/board-emulator/boards.cpp on explicit time: the firmware
// logic of the emulated motor and kicker boards, without ptys or clocks.
#include "boards.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace petrel::board_emulator {
namespace {

namespace serial = atlas::serial;
using json = Json;
using ::testing::HasSubstr;

constexpr double kPi = 3.14159265358979323846;

// Frames in @p bytes (all must parse cleanly).
std::vector<serial::Frame> Frames(const std::vector<std::uint8_t>& bytes) {
  serial::FrameParser parser;
  std::vector<serial::Frame> frames;
  parser.Feed(bytes.data(), bytes.size(), &frames);
  EXPECT_TRUE(parser.TakeErrors().empty());
  return frames;
}

std::vector<std::uint8_t> Bytes(const serial::Frame& f) {
  return serial::Encode(f);
}

struct Log {
  std::vector<json> events;
  EventSink sink() {
    return [this](const json& e) { events.push_back(e); };
  }
  std::vector<json> Of(const std::string& kind) const {
    std::vector<json> out;
    for (const json& e : events) {
      if (e.at("event") == kind) out.push_back(e);
    }
    return out;
  }
};

TEST(MotorBoardTest, CountsTheIntegralOfTheSetPointsAndStreamsAtItsRate) {
  Log log;
  MotorBoard dut({}, log.sink());
  std::vector<std::uint8_t> out;
  const auto cmd = Bytes(serial::Pack(serial::SetWheelSpeeds{1, {10.0, -5.0, 2.5}}));
  dut.Receive(cmd.data(), cmd.size(), 0.0, &out);
  EXPECT_TRUE(out.empty());  // no ACK unless --ack-wheels
  int frames = 0;
  for (int i = 1; i <= 30; ++i) {  // 0.3 s in 10 ms rounds
    dut.AdvanceTo(0.01 * i, &out);
    frames += static_cast<int>(Frames(out).size());
    out.clear();
  }
  // One frame per period (the first at t = 0.01, the board's first round).
  EXPECT_EQ(frames, 30);
  const double per_rad = 42000.0 / (2.0 * kPi);  // 4 x 500 CPR x 21:1 per turn
  EXPECT_EQ(dut.ticks()[0], std::lround(10.0 * 0.3 * per_rad));
  EXPECT_EQ(dut.ticks()[1], std::lround(-5.0 * 0.3 * per_rad));
  EXPECT_EQ(dut.ticks()[2], std::lround(2.5 * 0.3 * per_rad));
  const atlas::OmniKinematics k;
  EXPECT_DOUBLE_EQ(dut.yaw_rate(), k.TwistFromWheels({10.0, -5.0, 2.5}).wz);
  ASSERT_EQ(log.Of("wheels").size(), 1u);
  EXPECT_EQ(log.Of("wheels")[0]["seq"], 1);
  EXPECT_EQ(log.Of("wheels")[0]["wheel_rad_s"], json::array({10.0, -5.0, 2.5}));
}

TEST(MotorBoardTest, OdometryFramesCarryBoardTimeTicksAndGyro) {
  MotorBoardOptions o;
  o.odometry_hz = 50.0;
  MotorBoard dut(o, nullptr);
  std::vector<std::uint8_t> out;
  const auto cmd = Bytes(serial::Pack(serial::SetWheelSpeeds{1, {4.0, 4.0, 4.0}}));  // pure turn
  dut.Receive(cmd.data(), cmd.size(), 0.0, &out);
  dut.AdvanceTo(0.02, &out);
  const auto frames = Frames(out);
  ASSERT_EQ(frames.size(), 1u);
  const serial::Odometry odo = serial::UnpackOdometry(frames[0]);
  EXPECT_EQ(odo.board_time_us, 20000u);
  EXPECT_EQ(odo.ticks[0], std::lround(4.0 * 0.02 * 42000.0 / (2.0 * kPi)));
  // Equal wheel speeds turn the base on the spot: wz = r w / wheel_base.
  EXPECT_NEAR(odo.gyro_rad_s, 0.05 * 4.0 / 0.175, 0.0005);
  EXPECT_NEAR(dut.pose().x, 0.0, 1e-12);
  EXPECT_NEAR(dut.pose().theta, 0.02 * 0.05 * 4.0 / 0.175, 1e-12);
}

TEST(MotorBoardTest, WatchdogStopsTheWheelsHalfASecondAfterTheLastCommand) {
  Log log;
  MotorBoardOptions o;
  o.start_pose = {1.0, 2.0, 0.0};
  MotorBoard dut(o, log.sink());
  const atlas::OmniKinematics k;
  const Eigen::Vector3d w = k.WheelSpeeds({1.0, 0.0, 0.0});  // 1 m/s ahead
  std::vector<std::uint8_t> out;
  dut.AdvanceTo(0.1, &out);
  const auto cmd = Bytes(serial::Pack(serial::SetWheelSpeeds{1, {w[0], w[1], w[2]}}));
  dut.Receive(cmd.data(), cmd.size(), 0.1, &out);
  EXPECT_NEAR(dut.NextDeadline(), 0.11, 1e-9);  // the next odometry frame comes first
  for (int i = 1; i <= 100; ++i) dut.AdvanceTo(0.1 + 0.01 * i, &out);
  // Speeds are quantised to 0.01 rad/s on the wire: 1 m/s to within 0.2 %.
  EXPECT_NEAR(dut.pose().x, 1.5, 0.003);  // moved for 0.5 s exactly, then stopped
  EXPECT_NEAR(dut.pose().y, 2.0, 0.003);
  EXPECT_EQ(dut.wheel_rad_s(), (std::array<double, 3>{0.0, 0.0, 0.0}));
  EXPECT_EQ(dut.watchdog_stops(), 1);
  const auto stops = log.Of("watchdog");
  ASSERT_EQ(stops.size(), 1u);  // reported once, not every round
  EXPECT_DOUBLE_EQ(stops[0]["t_s"].get<double>(), 0.6);
  // A new command re-arms it.
  dut.Receive(cmd.data(), cmd.size(), 1.2, &out);
  dut.AdvanceTo(2.0, &out);
  EXPECT_EQ(log.Of("watchdog").size(), 2u);
  EXPECT_NEAR(dut.pose().x, 2.0, 0.005);
}

TEST(MotorBoardTest, CountersWrapAt32Bits) {
  MotorBoardOptions o;
  MotorBoard dut(o, nullptr);
  std::vector<std::uint8_t> out;
  // 80 rad/s for 4100 s is more than 2^31 counts: the counter wraps to negative.
  const auto cmd = Bytes(serial::Pack(serial::SetWheelSpeeds{1, {80.0, 0.0, 0.0}}));
  for (int i = 0; i <= 4100 * 4; ++i) {  // a command every 0.25 s keeps the watchdog quiet
    dut.Receive(cmd.data(), cmd.size(), 0.25 * i, &out);
    out.clear();
  }
  const long long total = std::llround(80.0 * 4100.0 * 42000.0 / (2.0 * kPi));
  ASSERT_GT(total, 2147483647LL);
  EXPECT_EQ(dut.ticks()[0], static_cast<std::int32_t>(static_cast<std::uint32_t>(total)));
  EXPECT_LT(dut.ticks()[0], 0);
}

TEST(MotorBoardTest, SaturatesAtTheMotorLimitAndSaysSo) {
  Log log;
  MotorBoard dut({}, log.sink());
  std::vector<std::uint8_t> out;
  const auto cmd = Bytes(serial::Pack(serial::SetWheelSpeeds{3, {120.0, -100.0, 5.0}}));
  dut.Receive(cmd.data(), cmd.size(), 0.0, &out);
  EXPECT_EQ(dut.wheel_rad_s(), (std::array<double, 3>{80.0, -80.0, 5.0}));
  ASSERT_EQ(log.Of("wheels").size(), 1u);
  EXPECT_EQ(log.Of("wheels")[0]["saturated_to"], json::array({80.0, -80.0, 5.0}));
}

TEST(MotorBoardTest, AcksAndQuietLogOnRequest) {
  Log log;
  MotorBoardOptions o;
  o.ack_wheels = true;
  o.quiet_wheels = true;
  MotorBoard dut(o, log.sink());
  std::vector<std::uint8_t> out;
  for (std::uint16_t seq = 1; seq <= 5; ++seq) {
    const double w = seq < 4 ? 1.0 : 2.0;  // changes once, at 4
    const auto cmd = Bytes(serial::Pack(serial::SetWheelSpeeds{seq, {w, w, w}}));
    dut.Receive(cmd.data(), cmd.size(), 0.02 * seq, &out);
  }
  const auto frames = Frames(out);
  ASSERT_EQ(frames.size(), 5u);
  EXPECT_EQ(serial::UnpackAck(frames[4]).sequence, 5);
  EXPECT_EQ(serial::UnpackAck(frames[4]).command_type, 0x01);
  const auto wheels = log.Of("wheels");
  ASSERT_EQ(wheels.size(), 2u);
  EXPECT_EQ(wheels[0]["seq"], 1);
  EXPECT_EQ(wheels[1]["seq"], 4);
  EXPECT_EQ(wheels[1]["n"], 4);
}

TEST(BoardTest, PingIsAnsweredWithTheFirmwareVersion) {
  KickerBoardOptions o;
  o.firmware_version = 7;
  Log log;
  KickerBoard dut(o, log.sink());
  std::vector<std::uint8_t> out;
  const auto ping = Bytes(serial::PackPing(42));
  dut.Receive(ping.data(), ping.size(), 1.0, &out);
  const auto frames = Frames(out);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].type, serial::FrameType::kPong);
  EXPECT_EQ(frames[0].payload, (std::vector<std::uint8_t>{42, 0, 7}));
  EXPECT_EQ(log.Of("ping").at(0)["board"], "kicker");
}

TEST(BoardTest, FramesOfTheOtherBoardGetAnErrorFrame) {
  Log log;
  MotorBoard motor({}, log.sink());
  std::vector<std::uint8_t> out;
  const auto kick = Bytes(serial::Pack(serial::KickCommand{1, 1.0, 0.0}));
  motor.Receive(kick.data(), kick.size(), 0.5, &out);
  auto frames = Frames(out);
  ASSERT_EQ(frames.size(), 1u);
  ASSERT_EQ(frames[0].type, serial::FrameType::kError);
  EXPECT_EQ(frames[0].payload[0], kErrorWrongBoard);
  EXPECT_EQ(std::string(frames[0].payload.begin() + 1, frames[0].payload.end()),
            "KICK is not a motor board command");
  const auto errors = log.Of("protocol_error");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_THAT(errors[0]["error"].get<std::string>(), HasSubstr("expected SET_WHEEL_SPEEDS"));
  EXPECT_EQ(errors[0]["error_frame"], true);

  KickerBoard kicker({}, log.sink());
  out.clear();
  const auto wheels = Bytes(serial::Pack(serial::SetWheelSpeeds{1, {1, 2, 3}}));
  kicker.Receive(wheels.data(), wheels.size(), 0.5, &out);
  frames = Frames(out);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].type, serial::FrameType::kError);
  EXPECT_EQ(kicker.protocol_errors(), 1);
}

TEST(BoardTest, MalformedBytesAreSkippedAndLoggedOnceEach) {
  Log log;
  MotorBoard dut({}, log.sink());
  std::vector<std::uint8_t> stream = {0x00, 0x13, 0x37};
  auto bad = Bytes(serial::PackPing(1));
  bad.back() ^= 0x01;  // CRC mismatch
  const auto good = Bytes(serial::PackPing(2));
  stream.insert(stream.end(), bad.begin(), bad.end());
  stream.insert(stream.end(), good.begin(), good.end());
  std::vector<std::uint8_t> out;
  for (const std::uint8_t b : stream) dut.Receive(&b, 1, 0.0, &out);  // split reads
  const auto frames = Frames(out);
  ASSERT_EQ(frames.size(), 1u);  // the good PING still gets its PONG
  EXPECT_EQ(frames[0].type, serial::FrameType::kPong);
  const auto errors = log.Of("protocol_error");
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_THAT(errors[0]["error"].get<std::string>(), HasSubstr("skipped 3 bytes"));
  EXPECT_THAT(errors[1]["error"].get<std::string>(), HasSubstr("CRC mismatch for PING"));
  EXPECT_EQ(errors[1]["error_frame"], false);
}

TEST(BoardTest, BadPayloadIsNamedInTheErrorFrame) {
  KickerBoard dut({}, nullptr);
  serial::Frame f = serial::Pack(serial::BallHandlerSetting{1, true, 1.0});
  f.payload[2] = 2;  // engaged must be 0 or 1
  const auto bytes = Bytes(f);
  std::vector<std::uint8_t> out;
  dut.Receive(bytes.data(), bytes.size(), 0.0, &out);
  const auto frames = Frames(out);
  ASSERT_EQ(frames.size(), 1u);
  ASSERT_EQ(frames[0].type, serial::FrameType::kError);
  EXPECT_EQ(frames[0].payload[0], kErrorBadPayload);
  EXPECT_THAT(std::string(frames[0].payload.begin() + 1, frames[0].payload.end()),
              HasSubstr("engaged byte is 2, expected 0 or 1"));
  EXPECT_EQ(dut.handler_settings(), 0);
}

TEST(KickerBoardTest, KicksAreRefusedWhileRecharging) {
  Log log;
  KickerBoardOptions o;
  o.recharge_s = 2.0;
  KickerBoard dut(o, log.sink());
  std::vector<std::uint8_t> out;
  auto kick = [&](std::uint16_t seq, double t) {
    out.clear();
    const auto bytes = Bytes(serial::Pack(serial::KickCommand{seq, 0.5, 0.3}));
    dut.Receive(bytes.data(), bytes.size(), t, &out);
    const auto frames = Frames(out);
    EXPECT_EQ(frames.size(), 1u);
    const serial::Ack a = serial::UnpackAck(frames.at(0));
    EXPECT_EQ(a.sequence, seq);
    EXPECT_EQ(a.command_type, 0x02);
    return a.status;
  };
  EXPECT_EQ(kick(1, 10.0), serial::Ack::Status::kApplied);
  EXPECT_EQ(kick(2, 11.0), serial::Ack::Status::kCharging);
  EXPECT_EQ(kick(3, 11.99), serial::Ack::Status::kCharging);
  EXPECT_EQ(kick(4, 12.0), serial::Ack::Status::kApplied);
  EXPECT_EQ(dut.kicks(), 2);
  EXPECT_EQ(dut.kicks_refused(), 2);
  const auto kicks = log.Of("kick");
  ASSERT_EQ(kicks.size(), 4u);
  EXPECT_EQ(kicks[1]["status"], "charging");
  EXPECT_DOUBLE_EQ(kicks[0]["strength"].get<double>(), 0.502);  // 128 / 255 on the wire
  EXPECT_DOUBLE_EQ(kicks[0]["lob_rad"].get<double>(), 0.3);
}

TEST(KickerBoardTest, BallHandlerIsAckedAndApplied) {
  Log log;
  KickerBoard dut({}, log.sink());
  std::vector<std::uint8_t> out;
  const auto bytes = Bytes(serial::Pack(serial::BallHandlerSetting{9, true, 12.5}));
  dut.Receive(bytes.data(), bytes.size(), 0.0, &out);
  const auto frames = Frames(out);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(serial::UnpackAck(frames[0]).sequence, 9);
  EXPECT_EQ(serial::UnpackAck(frames[0]).status, serial::Ack::Status::kApplied);
  EXPECT_TRUE(dut.engaged());
  EXPECT_DOUBLE_EQ(dut.drum_rad_s(), 12.5);
  EXPECT_EQ(log.Of("ball_handler").at(0)["engaged"], true);
}

TEST(BoardTest, BadOptionsAreRefused) {
  MotorBoardOptions o;
  o.odometry_hz = 0.0;
  EXPECT_THROW(MotorBoard(o, nullptr), std::invalid_argument);
  KickerBoardOptions k;
  k.recharge_s = -1.0;
  EXPECT_THROW(KickerBoard(k, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace petrel::board_emulator
