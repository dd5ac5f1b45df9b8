// Tests for atlas/src/serial_protocol.cpp, serial_port.cpp and serial_boards.cpp:
// the boards' protocol, round-tripped through a pseudo-terminal whose other end
// plays the board.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstring>

#include "petrel/atlas/serial_boards.h"
#include "petrel/atlas/serial_protocol.h"

namespace petrel::atlas {
namespace {

using ::testing::HasSubstr;
using namespace serial;

TEST(SerialProtocolTest, CrcIsCcittFalse) {
  const char* check = "123456789";
  EXPECT_EQ(Crc16(reinterpret_cast<const std::uint8_t*>(check), 9), 0x29B1);
}

TEST(SerialProtocolTest, EveryPayloadRoundTrips) {
  const SetWheelSpeeds w{7, {12.34, -56.78, 0.0}};
  const SetWheelSpeeds w2 = UnpackSetWheelSpeeds(DecodeFrame(Encode(Pack(w))));
  EXPECT_EQ(w2.sequence, 7);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(w2.wheel_rad_s[i], w.wheel_rad_s[i], 0.005);
  const KickCommand k = UnpackKick(DecodeFrame(Encode(Pack(KickCommand{3, 0.5, 0.3}))));
  EXPECT_NEAR(k.strength, 0.5, 1.0 / 255);
  EXPECT_NEAR(k.lob_angle_rad, 0.3, 0.005);
  const BallHandlerSetting b =
      UnpackBallHandler(DecodeFrame(Encode(Pack(BallHandlerSetting{4, true, 9.5}))));
  EXPECT_TRUE(b.engaged);
  EXPECT_NEAR(b.drum_rad_s, 9.5, 0.005);
  const Odometry o =
      UnpackOdometry(DecodeFrame(Encode(Pack(Odometry{123456, {-5, 70000, 2147483647}, -1.234}))));
  EXPECT_EQ(o.board_time_us, 123456u);
  EXPECT_EQ(o.ticks[0], -5);
  EXPECT_EQ(o.ticks[1], 70000);
  EXPECT_EQ(o.ticks[2], 2147483647);
  EXPECT_NEAR(o.gyro_rad_s, -1.234, 0.0005);
  const Battery full = UnpackBattery(DecodeFrame(Encode(Pack(Battery{24.123, 87.4}))));
  EXPECT_DOUBLE_EQ(full.volts, 24.123);
  EXPECT_DOUBLE_EQ(full.percent, 87.0);
  EXPECT_DOUBLE_EQ(UnpackBattery(Pack(Battery{0.0, -1.0})).percent, -1.0);  // 255: unknown
  Frame bad_charge = Pack(Battery{24.0, 50.0});
  bad_charge.payload[2] = 101;
  EXPECT_THAT([&] { UnpackBattery(bad_charge); },
              ::testing::ThrowsMessage<ProtocolError>(HasSubstr("BATTERY charge 101")));
  const Ack a = UnpackAck(DecodeFrame(Encode(Pack(Ack{9, 0x02, Ack::Status::kCharging}))));
  EXPECT_EQ(a.status, Ack::Status::kCharging);
  EXPECT_EQ(a.command_type, 0x02);
}

TEST(SerialProtocolTest, BadFramesNameTheByte) {
  std::vector<std::uint8_t> bytes = Encode(Pack(SetWheelSpeeds{1, {1, 2, 3}}));
  bytes[5] ^= 0xFF;  // corrupt the payload: the CRC (bytes 11-12) no longer matches
  EXPECT_THAT([&] { DecodeFrame(bytes); },
              ::testing::ThrowsMessage<ProtocolError>(::testing::AllOf(
                  HasSubstr("byte 11"), HasSubstr("CRC mismatch"), HasSubstr("SET_WHEEL_SPEEDS"))));
  EXPECT_THAT([&] { DecodeFrame({0x00}); }, ::testing::ThrowsMessage<ProtocolError>(
                                                HasSubstr("byte 0: got 0x00, expected sync")));
  EXPECT_THAT(
      [&] {
        DecodeFrame({kSync, 0x7f, 0});
      },
      ::testing::ThrowsMessage<ProtocolError>(HasSubstr("unknown frame type 0x7f")));
  EXPECT_THAT(
      [&] {
        DecodeFrame({kSync, 0x01, 3});
      },
      ::testing::ThrowsMessage<ProtocolError>(
          HasSubstr("length 3 for SET_WHEEL_SPEEDS, expected 8")));
  Frame short_odometry{FrameType::kOdometry, {1, 2, 3}};
  EXPECT_THAT([&] { UnpackOdometry(short_odometry); },
              ::testing::ThrowsMessage<ProtocolError>(
                  HasSubstr("ODOMETRY payload is 3 bytes, expected 18")));
}

TEST(SerialProtocolTest, ParserResynchronisesAfterGarbage) {
  std::vector<std::uint8_t> stream = {0x11, 0x22};
  const auto a = Encode(PackPing(1));
  auto bad = Encode(PackPing(2));
  bad.back() ^= 0x01;
  const auto c = Encode(PackPong(3, 1));
  stream.insert(stream.end(), a.begin(), a.end());
  stream.insert(stream.end(), bad.begin(), bad.end());
  stream.insert(stream.end(), c.begin(), c.end());
  FrameParser dut;
  std::vector<Frame> frames;
  // Fed a byte at a time: frames split across reads are reassembled.
  for (const std::uint8_t b : stream) dut.Feed(&b, 1, &frames);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].type, FrameType::kPing);
  EXPECT_EQ(frames[1].type, FrameType::kPong);
  const auto errors = dut.TakeErrors();
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_THAT(errors[0], HasSubstr("byte 0: skipped 2 bytes"));
  EXPECT_THAT(errors[1], HasSubstr("CRC mismatch for PING"));
  EXPECT_THAT(errors[1], HasSubstr("byte " + std::to_string(2 + a.size() + 5)));
}

// The board's side of a pseudo-terminal.
class PtyPeer {
 public:
  PtyPeer() {
    master_ = posix_openpt(O_RDWR | O_NOCTTY);
    EXPECT_GE(master_, 0);
    EXPECT_EQ(grantpt(master_), 0);
    EXPECT_EQ(unlockpt(master_), 0);
    slave_ = ptsname(master_);
  }
  ~PtyPeer() { close(master_); }
  const std::string& slave() const { return slave_; }
  void Send(const Frame& f) {
    const auto bytes = Encode(f);
    ASSERT_EQ(write(master_, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
  }
  void SendRaw(const std::vector<std::uint8_t>& bytes) {
    ASSERT_EQ(write(master_, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
  }
  // Frames the host sent, waiting (real time, for the kernel) until @p n arrived.
  std::vector<Frame> Receive(std::size_t n) {
    std::vector<Frame> frames;
    for (int i = 0; i < 100 && frames.size() < n; ++i) {
      pollfd p{master_, POLLIN, 0};
      if (poll(&p, 1, 20) <= 0) continue;
      std::uint8_t buf[256];
      const ssize_t got = read(master_, buf, sizeof(buf));
      if (got > 0) parser_.Feed(buf, static_cast<std::size_t>(got), &frames);
    }
    return frames;
  }

 private:
  int master_ = -1;
  std::string slave_;
  FrameParser parser_;
};

TEST(SerialBoardsTest, MotorBoardRoundTripsThroughAPty) {
  PtyPeer board;
  wisdom::ManualClock clock(wisdom::Seconds(5.0));
  SerialMotorBoard dut(board.slave(), 115200, clock);

  dut.SetWheelVelocities({10.0, -20.5, 30.25}, clock.Now());
  const auto got = board.Receive(1);
  ASSERT_EQ(got.size(), 1u);
  const SetWheelSpeeds cmd = UnpackSetWheelSpeeds(got[0]);
  EXPECT_EQ(cmd.sequence, 1);
  EXPECT_NEAR(cmd.wheel_rad_s[0], 10.0, 0.005);
  EXPECT_NEAR(cmd.wheel_rad_s[1], -20.5, 0.005);
  EXPECT_NEAR(cmd.wheel_rad_s[2], 30.25, 0.005);
  board.Send(Pack(Ack{cmd.sequence, 0x01, Ack::Status::kApplied}));

  // Two odometry frames, the second across the 32-bit wrap of wheel 2.
  board.Send(Pack(Odometry{1000, {100, -200, 2147483600}, 0.5}));
  board.Send(Pack(Odometry{11000, {150, -260, -2147483596}, 0.25}));
  std::vector<EncoderSample> enc;
  std::vector<GyroSample> gyro;
  for (int i = 0; i < 50 && enc.size() < 2; ++i) {
    dut.WaitAndPoll(std::chrono::milliseconds(20));
    dut.ReadEncoders(&enc);
  }
  dut.ReadGyro(&gyro);
  ASSERT_EQ(enc.size(), 2u);
  ASSERT_EQ(gyro.size(), 2u);
  EXPECT_EQ(enc[0].ticks[0], 100);
  EXPECT_EQ(enc[1].ticks[0], 150);
  EXPECT_EQ(enc[1].ticks[1], -260);
  EXPECT_EQ(enc[1].ticks[2] - enc[0].ticks[2], 100);  // unwrapped
  // Read together at the host's 5 s: stamped from the board's time, in order,
  // about when they came.
  EXPECT_NEAR(wisdom::ToSeconds(enc[1].stamp), 5.0, 1e-3);
  EXPECT_GT(enc[1].stamp, enc[0].stamp);
  EXPECT_NEAR(gyro[1].rate_rad_s, 0.25, 0.0005);
  const auto acks = dut.TakeAcks();
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].sequence, 1);

  // The battery: unknown until the board's BATTERY frame says.
  EXPECT_EQ(dut.BatteryLevel(), -1.0);
  board.Send(Pack(Battery{23.9, 64.0}));
  for (int i = 0; i < 50 && dut.BatteryLevel() < 0.0; ++i) {
    dut.WaitAndPoll(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(dut.BatteryLevel(), 64.0);

  // Line noise and a board error are reported, not thrown.
  board.SendRaw({0x00, 0x13, 0x37});
  board.Send(PackError(3, "motor 2 overcurrent"));
  for (int i = 0; i < 50 && dut.errors().size() < 2; ++i)
    dut.WaitAndPoll(std::chrono::milliseconds(20));
  ASSERT_EQ(dut.errors().size(), 2u);
  EXPECT_THAT(dut.errors()[0], HasSubstr("skipped 3 bytes"));
  EXPECT_THAT(dut.errors()[1], HasSubstr("motor 2 overcurrent"));

  dut.Ping();
  ASSERT_EQ(board.Receive(1).at(0).type, FrameType::kPing);
  board.Send(PackPong(2, 1));
  for (int i = 0; i < 50 && dut.pongs() < 1; ++i) dut.WaitAndPoll(std::chrono::milliseconds(20));
  EXPECT_EQ(dut.pongs(), 1);
}

TEST(SerialBoardsTest, KickerBoardRoundTripsThroughAPty) {
  PtyPeer board;
  SerialKickerBoard dut(board.slave(), 115200);
  dut.SetBallHandler(true, 10.0, wisdom::Time{0});
  dut.Kick(0.75, 0.0, wisdom::Time{0});
  const auto got = board.Receive(2);
  ASSERT_EQ(got.size(), 2u);
  const BallHandlerSetting h = UnpackBallHandler(got[0]);
  EXPECT_TRUE(h.engaged);
  EXPECT_NEAR(h.drum_rad_s, 10.0, 0.005);
  const KickCommand k = UnpackKick(got[1]);
  EXPECT_NEAR(k.strength, 0.75, 1.0 / 255);
  board.Send(Pack(Ack{k.sequence, 0x02, Ack::Status::kCharging}));
  std::vector<Ack> acks;
  for (int i = 0; i < 50 && acks.empty(); ++i) {
    dut.WaitAndPoll(std::chrono::milliseconds(20));
    acks = dut.TakeAcks();
  }
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].status, Ack::Status::kCharging);
  EXPECT_THROW(dut.Kick(1.5, 0.0, wisdom::Time{0}), std::invalid_argument);
}

TEST(SerialBoardsTest, MissingDeviceIsNamed) {
  EXPECT_THAT(
      [] { SerialPort("/dev/does-not-exist-petrel", 115200); },
      ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("/dev/does-not-exist-petrel")));
  EXPECT_THROW(SerialPort("/dev/null", 12345), std::invalid_argument);
  EXPECT_THAT([] { SerialPort("/dev/null", 115200); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("not a terminal")));
}

}  // namespace
}  // namespace petrel::atlas
