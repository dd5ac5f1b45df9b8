#pragma once
/// @file
/// The byte protocol between the robot computer and its motor and kicker boards
/// (docs/serial-protocol.md): framed, length-prefixed, CRC-checked messages.
///
///     0xA5 | type | length | payload (length bytes, <= 64) | CRC-16 (LE)
///
/// The CRC is CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF) over type, length
/// and payload. Integers are little-endian.

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace petrel::atlas::serial {

inline constexpr std::uint8_t kSync = 0xA5;
inline constexpr std::size_t kMaxPayload = 64;
inline constexpr std::size_t kOverhead = 5;  ///< sync, type, length, 2 CRC bytes

/// Message types. Host to board below 0x80, board to host from 0x80.
enum class FrameType : std::uint8_t {
  kSetWheelSpeeds = 0x01,  ///< motor board: three wheel set points
  kKick = 0x02,            ///< kicker board: fire once
  kBallHandler = 0x03,     ///< kicker board: drum position and speed
  kPing = 0x04,            ///< any board: answer with kPong
  kOdometry = 0x81,        ///< motor board: encoder counters and gyro, periodically
  kAck = 0x82,             ///< any board: a command was applied (or refused)
  kPong = 0x83,            ///< any board: answer to kPing
  kError = 0x84,           ///< any board: a fault, with text
  kBattery = 0x85,         ///< motor board: the drive battery, about once a second
};
/// "SET_WHEEL_SPEEDS", ..., or "0x7f" for an unknown type.
std::string FrameTypeName(std::uint8_t type);
/// True if @p type is one of FrameType.
bool IsKnownFrameType(std::uint8_t type);

/// A bad byte sequence: says at which byte of the input and what was expected.
class ProtocolError : public std::runtime_error {
 public:
  ProtocolError(std::size_t byte_offset, const std::string& what);
  std::size_t byte_offset() const { return byte_offset_; }

 private:
  std::size_t byte_offset_;
};

/// One decoded frame.
struct Frame {
  FrameType type = FrameType::kPing;
  std::vector<std::uint8_t> payload;
};

/// CRC-16/CCITT-FALSE of @p data.
std::uint16_t Crc16(const std::uint8_t* data, std::size_t size);

/// The bytes of @p frame on the wire. @throws std::invalid_argument if the
/// payload is longer than kMaxPayload.
std::vector<std::uint8_t> Encode(const Frame& frame);

/// Decodes exactly one frame from @p bytes. @throws ProtocolError naming the
/// byte (missing sync, unknown type, bad length, truncated, CRC mismatch,
/// trailing bytes).
Frame DecodeFrame(const std::vector<std::uint8_t>& bytes);

/// Splits a byte stream into frames. Bad bytes are skipped up to the next sync
/// byte; each skip is reported in errors() with the stream offset.
class FrameParser {
 public:
  /// Consumes @p size bytes; appends every complete frame to @p frames.
  void Feed(const std::uint8_t* data, std::size_t size, std::vector<Frame>* frames);
  /// What went wrong since the last call, oldest first ("byte 17: CRC
  /// mismatch ..."); at most the newest 256 are kept.
  std::vector<std::string> TakeErrors();
  /// Bytes consumed since construction.
  std::size_t offset() const { return offset_; }

 private:
  std::vector<std::uint8_t> buffer_;
  std::size_t buffer_start_ = 0;  // stream offset of buffer_[0]
  std::size_t skip_start_ = 0;    // stream offset where skipped garbage began
  std::size_t skipped_ = 0;       // garbage bytes not reported yet
  std::size_t offset_ = 0;
  std::vector<std::string> errors_;
};

//------------------------------------------ payloads ---------------------------------------------

/// kSetWheelSpeeds: sequence, then each wheel in 0.01 rad/s as int16.
struct SetWheelSpeeds {
  std::uint16_t sequence = 0;
  std::array<double, 3> wheel_rad_s{};  ///< clamped to +-327.67 rad/s on the wire
};
/// kKick: sequence, strength in 1/255, lob angle in 0.01 rad.
struct KickCommand {
  std::uint16_t sequence = 0;
  double strength = 0.0;       ///< [0, 1]
  double lob_angle_rad = 0.0;  ///< [0, 2.55]
};
/// kBallHandler: sequence, engaged (0/1), drum speed in 0.01 rad/s as int16.
struct BallHandlerSetting {
  std::uint16_t sequence = 0;
  bool engaged = false;
  double drum_rad_s = 0.0;
};
/// kOdometry: board time [us], three cumulative int32 counters, gyro in mrad/s.
struct Odometry {
  std::uint32_t board_time_us = 0;
  std::array<std::int32_t, 3> ticks{};
  double gyro_rad_s = 0.0;  ///< +-32.767 rad/s on the wire
};
/// kBattery: voltage in mV (uint16) and charge in percent (uint8, 0..100; 255: the
/// board cannot tell).
struct Battery {
  double volts = 0.0;
  double percent = -1.0;  ///< 0..100, or -1 (255 on the wire): unknown
};
/// kAck: sequence and type of the command, and its status.
struct Ack {
  enum class Status : std::uint8_t { kApplied = 0, kRefused = 1, kCharging = 2 };
  std::uint16_t sequence = 0;
  std::uint8_t command_type = 0;
  Status status = Status::kApplied;
};

Frame Pack(const SetWheelSpeeds& m);
Frame Pack(const KickCommand& m);
Frame Pack(const BallHandlerSetting& m);
Frame Pack(const Odometry& m);
Frame Pack(const Ack& m);
Frame Pack(const Battery& m);
Frame PackPing(std::uint16_t sequence);
Frame PackPong(std::uint16_t sequence, std::uint8_t version);
Frame PackError(std::uint8_t code, const std::string& text);

/// Payload decoders. @throws ProtocolError (offset = payload byte) if the frame
/// has another type or its payload another length than the type defines.
SetWheelSpeeds UnpackSetWheelSpeeds(const Frame& f);
KickCommand UnpackKick(const Frame& f);
BallHandlerSetting UnpackBallHandler(const Frame& f);
Odometry UnpackOdometry(const Frame& f);
Ack UnpackAck(const Frame& f);
/// Also throws if the charge is neither 0..100 nor 255.
Battery UnpackBattery(const Frame& f);

}  // namespace petrel::atlas::serial
