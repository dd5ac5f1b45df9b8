#include "petrel/atlas/serial_protocol.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace petrel::atlas::serial {
namespace {

std::string Hex(unsigned v, int digits) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "0x%0*x", digits, v);
  return buf;
}

// Payload length each type requires; -1 for variable (kError: 1..64).
int PayloadLength(std::uint8_t type) {
  switch (static_cast<FrameType>(type)) {
    case FrameType::kSetWheelSpeeds: return 8;
    case FrameType::kKick: return 4;
    case FrameType::kBallHandler: return 5;
    case FrameType::kPing: return 2;
    case FrameType::kOdometry: return 18;
    case FrameType::kAck: return 4;
    case FrameType::kPong: return 3;
    case FrameType::kBattery: return 3;
    case FrameType::kError: return -1;
  }
  return -1;
}

void Put16(std::vector<std::uint8_t>* p, std::uint16_t v) {
  p->push_back(static_cast<std::uint8_t>(v & 0xFF));
  p->push_back(static_cast<std::uint8_t>(v >> 8));
}
void Put32(std::vector<std::uint8_t>* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p->push_back(static_cast<std::uint8_t>((v >> (8 * i)) & 0xFF));
}
std::uint16_t Get16(const std::vector<std::uint8_t>& p, std::size_t at) {
  return static_cast<std::uint16_t>(p[at] | (p[at + 1] << 8));
}
std::uint32_t Get32(const std::vector<std::uint8_t>& p, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i)
    v |= static_cast<std::uint32_t>(p[at + static_cast<std::size_t>(i)]) << (8 * i);
  return v;
}
// Scaled, rounded and saturated to int16.
std::uint16_t Fixed16(double value, double unit) {
  const double q = std::clamp(std::round(value / unit), -32767.0, 32767.0);
  return static_cast<std::uint16_t>(static_cast<std::int16_t>(q));
}
double FromFixed16(std::uint16_t raw, double unit) {
  return static_cast<std::int16_t>(raw) * unit;
}

void Expect(const Frame& f, FrameType type) {
  if (f.type != type) {
    throw ProtocolError(1, "frame type " + FrameTypeName(static_cast<std::uint8_t>(f.type)) +
                               ", expected " + FrameTypeName(static_cast<std::uint8_t>(type)));
  }
  const int want = PayloadLength(static_cast<std::uint8_t>(type));
  if (want >= 0 && f.payload.size() != static_cast<std::size_t>(want)) {
    throw ProtocolError(3, FrameTypeName(static_cast<std::uint8_t>(type)) + " payload is " +
                               std::to_string(f.payload.size()) + " bytes, expected " +
                               std::to_string(want));
  }
}

// Checks the header at bytes[at..at+2]; returns the error text or empty.
std::string HeaderError(std::uint8_t type, std::uint8_t length) {
  if (!IsKnownFrameType(type)) return "unknown frame type " + Hex(type, 2);
  const int want = PayloadLength(type);
  if (want >= 0 && length != want) {
    return "length " + std::to_string(length) + " for " + FrameTypeName(type) + ", expected " +
           std::to_string(want);
  }
  if (want < 0 && (length < 1 || length > kMaxPayload)) {
    return "length " + std::to_string(length) + " for " + FrameTypeName(type) + ", expected 1.." +
           std::to_string(kMaxPayload);
  }
  return {};
}

}  // namespace

ProtocolError::ProtocolError(std::size_t byte_offset, const std::string& what)
    : std::runtime_error("byte " + std::to_string(byte_offset) + ": " + what),
      byte_offset_(byte_offset) {}

std::string FrameTypeName(std::uint8_t type) {
  switch (static_cast<FrameType>(type)) {
    case FrameType::kSetWheelSpeeds: return "SET_WHEEL_SPEEDS";
    case FrameType::kKick: return "KICK";
    case FrameType::kBallHandler: return "BALL_HANDLER";
    case FrameType::kPing: return "PING";
    case FrameType::kOdometry: return "ODOMETRY";
    case FrameType::kAck: return "ACK";
    case FrameType::kPong: return "PONG";
    case FrameType::kError: return "ERROR";
    case FrameType::kBattery: return "BATTERY";
  }
  return Hex(type, 2);
}

bool IsKnownFrameType(std::uint8_t type) {
  switch (static_cast<FrameType>(type)) {
    case FrameType::kSetWheelSpeeds:
    case FrameType::kKick:
    case FrameType::kBallHandler:
    case FrameType::kPing:
    case FrameType::kOdometry:
    case FrameType::kAck:
    case FrameType::kPong:
    case FrameType::kError:
    case FrameType::kBattery: return true;
  }
  return false;
}

std::uint16_t Crc16(const std::uint8_t* data, std::size_t size) {
  std::uint16_t crc = 0xFFFF;
  for (std::size_t i = 0; i < size; ++i) {
    crc = static_cast<std::uint16_t>(crc ^ (data[i] << 8));
    for (int b = 0; b < 8; ++b) {
      crc = (crc & 0x8000) ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021)
                           : static_cast<std::uint16_t>(crc << 1);
    }
  }
  return crc;
}

std::vector<std::uint8_t> Encode(const Frame& frame) {
  if (frame.payload.size() > kMaxPayload) {
    throw std::invalid_argument("serial: payload of " + std::to_string(frame.payload.size()) +
                                " bytes exceeds " + std::to_string(kMaxPayload));
  }
  std::vector<std::uint8_t> out;
  out.reserve(frame.payload.size() + kOverhead);
  out.push_back(kSync);
  out.push_back(static_cast<std::uint8_t>(frame.type));
  out.push_back(static_cast<std::uint8_t>(frame.payload.size()));
  out.insert(out.end(), frame.payload.begin(), frame.payload.end());
  Put16(&out, Crc16(out.data() + 1, out.size() - 1));
  return out;
}

Frame DecodeFrame(const std::vector<std::uint8_t>& bytes) {
  if (bytes.empty() || bytes[0] != kSync) {
    throw ProtocolError(0, bytes.empty() ? "empty input, expected sync byte 0xa5"
                                         : "got " + Hex(bytes[0], 2) + ", expected sync byte 0xa5");
  }
  if (bytes.size() < 3)
    throw ProtocolError(bytes.size(), "truncated header, expected type and length");
  const std::string header = HeaderError(bytes[1], bytes[2]);
  if (!header.empty()) throw ProtocolError(IsKnownFrameType(bytes[1]) ? 2 : 1, header);
  const std::size_t total = bytes[2] + kOverhead;
  if (bytes.size() < total) {
    throw ProtocolError(bytes.size(), "truncated frame: " + std::to_string(bytes.size()) +
                                          " bytes, expected " + std::to_string(total));
  }
  const std::uint16_t crc = Crc16(bytes.data() + 1, total - 3);
  const std::uint16_t got = Get16(bytes, total - 2);
  if (crc != got) {
    throw ProtocolError(total - 2, "CRC mismatch for " + FrameTypeName(bytes[1]) + ": got " +
                                       Hex(got, 4) + ", expected " + Hex(crc, 4));
  }
  if (bytes.size() > total) {
    throw ProtocolError(total, std::to_string(bytes.size() - total) +
                                   " trailing bytes after the frame, expected none");
  }
  Frame f;
  f.type = static_cast<FrameType>(bytes[1]);
  f.payload.assign(bytes.begin() + 3, bytes.begin() + static_cast<std::ptrdiff_t>(total - 2));
  return f;
}

void FrameParser::Feed(const std::uint8_t* data, std::size_t size, std::vector<Frame>* frames) {
  buffer_.insert(buffer_.end(), data, data + size);
  offset_ += size;
  std::size_t i = 0;
  auto skip_to_next_sync = [&](std::size_t from) {
    std::size_t j = from;
    while (j < buffer_.size() && buffer_[j] != kSync) ++j;
    return j;
  };
  while (i < buffer_.size()) {
    if (buffer_[i] != kSync) {
      // Garbage: counted until the next sync byte, then reported once.
      const std::size_t j = skip_to_next_sync(i);
      if (skipped_ == 0) skip_start_ = buffer_start_ + i;
      skipped_ += j - i;
      i = j;
      continue;
    }
    if (skipped_ > 0) {
      errors_.push_back("byte " + std::to_string(skip_start_) + ": skipped " +
                        std::to_string(skipped_) + " bytes, expected sync byte 0xa5");
      skipped_ = 0;
    }
    if (buffer_.size() - i < 3) break;  // header incomplete
    const std::string header = HeaderError(buffer_[i + 1], buffer_[i + 2]);
    if (!header.empty()) {
      errors_.push_back("byte " + std::to_string(buffer_start_ + i + 1) + ": " + header);
      i = skip_to_next_sync(i + 1);
      continue;
    }
    const std::size_t total = buffer_[i + 2] + kOverhead;
    if (buffer_.size() - i < total) break;  // frame incomplete
    const std::uint16_t crc = Crc16(buffer_.data() + i + 1, total - 3);
    const std::uint16_t got = Get16(buffer_, i + total - 2);
    if (crc != got) {
      errors_.push_back("byte " + std::to_string(buffer_start_ + i + total - 2) +
                        ": CRC mismatch for " + FrameTypeName(buffer_[i + 1]) + ": got " +
                        Hex(got, 4) + ", expected " + Hex(crc, 4));
      i = skip_to_next_sync(i + 1);
      continue;
    }
    Frame f;
    f.type = static_cast<FrameType>(buffer_[i + 1]);
    f.payload.assign(buffer_.begin() + static_cast<std::ptrdiff_t>(i + 3),
                     buffer_.begin() + static_cast<std::ptrdiff_t>(i + total - 2));
    frames->push_back(std::move(f));
    i += total;
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(i));
  buffer_start_ += i;
  if (errors_.size() > 256) {
    errors_.erase(errors_.begin(), errors_.end() - 256);
  }
}

std::vector<std::string> FrameParser::TakeErrors() {
  std::vector<std::string> out;
  out.swap(errors_);
  return out;
}

Frame Pack(const SetWheelSpeeds& m) {
  Frame f{FrameType::kSetWheelSpeeds, {}};
  Put16(&f.payload, m.sequence);
  for (const double w : m.wheel_rad_s) Put16(&f.payload, Fixed16(w, 0.01));
  return f;
}

Frame Pack(const KickCommand& m) {
  Frame f{FrameType::kKick, {}};
  Put16(&f.payload, m.sequence);
  f.payload.push_back(
      static_cast<std::uint8_t>(std::lround(std::clamp(m.strength, 0.0, 1.0) * 255)));
  f.payload.push_back(
      static_cast<std::uint8_t>(std::lround(std::clamp(m.lob_angle_rad, 0.0, 2.55) * 100)));
  return f;
}

Frame Pack(const BallHandlerSetting& m) {
  Frame f{FrameType::kBallHandler, {}};
  Put16(&f.payload, m.sequence);
  f.payload.push_back(m.engaged ? 1 : 0);
  Put16(&f.payload, Fixed16(m.drum_rad_s, 0.01));
  return f;
}

Frame Pack(const Odometry& m) {
  Frame f{FrameType::kOdometry, {}};
  Put32(&f.payload, m.board_time_us);
  for (const std::int32_t t : m.ticks) Put32(&f.payload, static_cast<std::uint32_t>(t));
  Put16(&f.payload, Fixed16(m.gyro_rad_s, 0.001));
  return f;
}

Frame Pack(const Ack& m) {
  Frame f{FrameType::kAck, {}};
  Put16(&f.payload, m.sequence);
  f.payload.push_back(m.command_type);
  f.payload.push_back(static_cast<std::uint8_t>(m.status));
  return f;
}

Frame Pack(const Battery& m) {
  Frame f{FrameType::kBattery, {}};
  Put16(&f.payload,
        static_cast<std::uint16_t>(std::clamp(std::lround(m.volts * 1000.0), 0L, 65535L)));
  f.payload.push_back(
      m.percent < 0.0 ? 255
                      : static_cast<std::uint8_t>(std::clamp(std::lround(m.percent), 0L, 100L)));
  return f;
}

Frame PackPing(std::uint16_t sequence) {
  Frame f{FrameType::kPing, {}};
  Put16(&f.payload, sequence);
  return f;
}

Frame PackPong(std::uint16_t sequence, std::uint8_t version) {
  Frame f{FrameType::kPong, {}};
  Put16(&f.payload, sequence);
  f.payload.push_back(version);
  return f;
}

Frame PackError(std::uint8_t code, const std::string& text) {
  Frame f{FrameType::kError, {}};
  const std::size_t n = std::min(text.size(), kMaxPayload - 1);
  f.payload.reserve(n + 1);
  f.payload.push_back(code);
  for (std::size_t i = 0; i < n; ++i) f.payload.push_back(static_cast<std::uint8_t>(text[i]));
  return f;
}

SetWheelSpeeds UnpackSetWheelSpeeds(const Frame& f) {
  Expect(f, FrameType::kSetWheelSpeeds);
  SetWheelSpeeds m;
  m.sequence = Get16(f.payload, 0);
  for (std::size_t i = 0; i < 3; ++i)
    m.wheel_rad_s[i] = FromFixed16(Get16(f.payload, 2 + 2 * i), 0.01);
  return m;
}

KickCommand UnpackKick(const Frame& f) {
  Expect(f, FrameType::kKick);
  return {Get16(f.payload, 0), f.payload[2] / 255.0, f.payload[3] / 100.0};
}

BallHandlerSetting UnpackBallHandler(const Frame& f) {
  Expect(f, FrameType::kBallHandler);
  if (f.payload[2] > 1) {
    throw ProtocolError(
        5, "BALL_HANDLER engaged byte is " + std::to_string(f.payload[2]) + ", expected 0 or 1");
  }
  return {Get16(f.payload, 0), f.payload[2] == 1, FromFixed16(Get16(f.payload, 3), 0.01)};
}

Odometry UnpackOdometry(const Frame& f) {
  Expect(f, FrameType::kOdometry);
  Odometry m;
  m.board_time_us = Get32(f.payload, 0);
  for (std::size_t i = 0; i < 3; ++i)
    m.ticks[i] = static_cast<std::int32_t>(Get32(f.payload, 4 + 4 * i));
  m.gyro_rad_s = FromFixed16(Get16(f.payload, 16), 0.001);
  return m;
}

Battery UnpackBattery(const Frame& f) {
  Expect(f, FrameType::kBattery);
  const std::uint8_t charge = f.payload[2];
  if (charge > 100 && charge != 255) {
    throw ProtocolError(
        5, "BATTERY charge " + std::to_string(charge) + ", expected 0..100 or 255 (unknown)");
  }
  return {Get16(f.payload, 0) / 1000.0, charge == 255 ? -1.0 : static_cast<double>(charge)};
}

Ack UnpackAck(const Frame& f) {
  Expect(f, FrameType::kAck);
  if (f.payload[3] > 2) {
    throw ProtocolError(6, "ACK status " + std::to_string(f.payload[3]) + ", expected 0..2");
  }
  return {Get16(f.payload, 0), f.payload[2], static_cast<Ack::Status>(f.payload[3])};
}

}  // namespace petrel::atlas::serial
