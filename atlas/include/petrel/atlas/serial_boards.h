#pragma once
/// @file
/// The real motor and kicker boards behind serial ports, speaking the protocol
/// of serial_protocol.h (docs/serial-protocol.md).

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "petrel/atlas/ball_handler.h"
#include "petrel/atlas/battery_gauge.h"
#include "petrel/atlas/gyro.h"
#include "petrel/atlas/kicker.h"
#include "petrel/atlas/serial_port.h"
#include "petrel/atlas/serial_protocol.h"
#include "petrel/atlas/wheel_encoders.h"
#include "petrel/atlas/wheel_motors.h"
#include "petrel/wisdom/clock.h"

namespace petrel::atlas {

/// The motor board: takes wheel set points, streams ODOMETRY frames (encoder
/// counters and the gyro). Samples are stamped on the host clock from the
/// board's own time: the board time plus the smallest host-minus-board offset
/// seen (the transfer only ever adds delay), so frames read together keep the
/// spacing the board sampled them with.
class SerialMotorBoard final : public WheelMotors,
                               public WheelEncoders,
                               public Gyro,
                               public BatteryGauge {
 public:
  /// Opens @p device. @throws std::runtime_error as SerialPort does.
  SerialMotorBoard(const std::string& device, int baud, const wisdom::Clock& clock);

  void SetWheelVelocities(const std::array<double, 3>& wheel_rad_s, wisdom::Time stamp) override;
  std::size_t ReadEncoders(std::vector<EncoderSample>* out) override;
  std::size_t ReadGyro(std::vector<GyroSample>* out) override;
  /// The charge of the board's last BATTERY frame; unknown before one came.
  double BatteryLevel() override;

  /// Reads and parses what the board sent; called by the Read* methods.
  void Poll();
  /// Waits for bytes from the board (real time), then polls. True if any came.
  bool WaitAndPoll(std::chrono::milliseconds timeout);
  /// Sends PING; the PONG is counted in pongs().
  void Ping();
  int pongs() const { return pongs_; }
  /// ACKs received, oldest first (kept until read).
  std::vector<serial::Ack> TakeAcks();
  /// Protocol errors and board ERROR frames, oldest first.
  const std::vector<std::string>& errors() const { return errors_; }
  /// errors(), emptied (a long-running robot reports each once).
  std::vector<std::string> TakeErrors() { return std::exchange(errors_, {}); }

 private:
  SerialPort port_;
  const wisdom::Clock& clock_;
  serial::FrameParser parser_;
  std::uint16_t sequence_ = 0;
  wisdom::Time StampOf(std::uint32_t board_time_us, wisdom::Time received);

  bool have_ticks_ = false;
  std::array<std::int32_t, 3> last_raw_{};
  // The board's clock, unwrapped, and its offset to the host's.
  bool have_board_time_ = false;
  std::uint32_t last_board_raw_ = 0;
  std::int64_t board_us_ = 0;
  wisdom::Duration offset_{0};
  wisdom::Time last_stamp_{0};
  std::array<std::int64_t, 3> ticks_{};  // unwrapped cumulative counters
  std::vector<EncoderSample> encoder_queue_;
  std::vector<GyroSample> gyro_queue_;
  double battery_ = -1.0;  // wisdom::kBatteryUnknown
  std::vector<serial::Ack> acks_;
  std::vector<std::string> errors_;
  int pongs_ = 0;
  std::vector<std::uint8_t> rx_;
  std::vector<serial::Frame> frames_;
};

/// The kicker board: fires the kicker, drives the ball-handler drum.
class SerialKickerBoard final : public Kicker, public BallHandler {
 public:
  SerialKickerBoard(const std::string& device, int baud);
  void Kick(double strength, double lob_angle_rad, wisdom::Time stamp) override;
  void SetBallHandler(bool engaged, double drum_rad_s, wisdom::Time stamp) override;
  /// Reads ACKs and errors the board sent.
  void Poll();
  bool WaitAndPoll(std::chrono::milliseconds timeout);
  std::vector<serial::Ack> TakeAcks();
  const std::vector<std::string>& errors() const { return errors_; }
  /// errors(), emptied (a long-running robot reports each once).
  std::vector<std::string> TakeErrors() { return std::exchange(errors_, {}); }

 private:
  SerialPort port_;
  serial::FrameParser parser_;
  std::uint16_t sequence_ = 0;
  std::vector<serial::Ack> acks_;
  std::vector<std::string> errors_;
  std::vector<std::uint8_t> rx_;
  std::vector<serial::Frame> frames_;
};

}  // namespace petrel::atlas
