#include "petrel/atlas/serial_boards.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace petrel::atlas {
namespace {

// Board frames that every board may send: ACK, PONG, ERROR. Returns true if handled.
bool HandleCommon(const serial::Frame& f, std::vector<serial::Ack>* acks,
                  std::vector<std::string>* errors, int* pongs) {
  switch (f.type) {
    case serial::FrameType::kAck: acks->push_back(serial::UnpackAck(f)); return true;
    case serial::FrameType::kPong:
      if (pongs) ++*pongs;
      return true;
    case serial::FrameType::kError:
      errors->push_back("board error " + std::to_string(f.payload[0]) + ": " +
                        std::string(f.payload.begin() + 1, f.payload.end()));
      return true;
    default: return false;
  }
}

void MoveParserErrors(serial::FrameParser* parser, std::vector<std::string>* errors) {
  for (std::string& e : parser->TakeErrors()) errors->push_back(std::move(e));
}

}  // namespace

SerialMotorBoard::SerialMotorBoard(const std::string& device, int baud, const wisdom::Clock& clock)
    : port_(device, baud), clock_(clock) {}

void SerialMotorBoard::SetWheelVelocities(const std::array<double, 3>& wheel_rad_s,
                                          wisdom::Time /*stamp*/) {
  serial::SetWheelSpeeds m;
  m.sequence = ++sequence_;
  m.wheel_rad_s = wheel_rad_s;
  port_.Write(serial::Encode(serial::Pack(m)));
}

void SerialMotorBoard::Ping() {
  port_.Write(serial::Encode(serial::PackPing(++sequence_)));
}

void SerialMotorBoard::Poll() {
  rx_.clear();
  port_.ReadAvailable(&rx_);
  if (rx_.empty()) return;
  frames_.clear();
  parser_.Feed(rx_.data(), rx_.size(), &frames_);
  MoveParserErrors(&parser_, &errors_);
  const wisdom::Time now = clock_.Now();
  for (const serial::Frame& f : frames_) {
    try {
      if (HandleCommon(f, &acks_, &errors_, &pongs_)) continue;
      if (f.type == serial::FrameType::kBattery) {
        battery_ = serial::UnpackBattery(f).percent;
        continue;
      }
      if (f.type != serial::FrameType::kOdometry) {
        errors_.push_back("motor board sent " +
                          serial::FrameTypeName(static_cast<std::uint8_t>(f.type)) +
                          ", expected ODOMETRY, BATTERY, ACK, PONG or ERROR");
        continue;
      }
      const serial::Odometry o = serial::UnpackOdometry(f);
      for (std::size_t i = 0; i < 3; ++i) {
        // 32-bit counters wrap; their differences do not (at < 2^31 counts per frame).
        if (have_ticks_) {
          ticks_[i] += static_cast<std::int32_t>(static_cast<std::uint32_t>(o.ticks[i]) -
                                                 static_cast<std::uint32_t>(last_raw_[i]));
        } else {
          ticks_[i] = o.ticks[i];
        }
        last_raw_[i] = o.ticks[i];
      }
      have_ticks_ = true;
      const wisdom::Time stamp = StampOf(o.board_time_us, now);
      encoder_queue_.push_back({stamp, ticks_});
      gyro_queue_.push_back({stamp, o.gyro_rad_s});
    } catch (const serial::ProtocolError& e) {
      errors_.push_back(std::string("motor board frame: ") + e.what());
    }
  }
}

double SerialMotorBoard::BatteryLevel() {
  return battery_;  // as of the last Poll (the body reads the encoders first)
}

wisdom::Time SerialMotorBoard::StampOf(std::uint32_t board_time_us, wisdom::Time received) {
  constexpr wisdom::Duration kResync = std::chrono::milliseconds(200);
  if (have_board_time_) {
    const auto step = static_cast<std::int32_t>(board_time_us - last_board_raw_);
    if (step < 0) {
      have_board_time_ = false;  // the board restarted: its clock begins again
    } else {
      board_us_ += step;
    }
  }
  const wisdom::Time board = std::chrono::microseconds(board_us_);
  if (!have_board_time_) {
    board_us_ = 0;
    offset_ = received - wisdom::Time(0);
    have_board_time_ = true;
  } else {
    const wisdom::Duration seen = received - board;
    // The smallest offset is the least delayed frame; a much larger one means
    // the host clock jumped or the board's drifted: follow it.
    if (seen < offset_ || seen - offset_ > kResync) offset_ = seen;
  }
  last_board_raw_ = board_time_us;
  wisdom::Time stamp = wisdom::Time(std::chrono::microseconds(board_us_)) + offset_;
  // Never later than received, never before the previous frame.
  stamp = std::min(stamp, received);
  if (stamp <= last_stamp_) stamp = last_stamp_ + std::chrono::microseconds(1);
  last_stamp_ = stamp;
  return stamp;
}

bool SerialMotorBoard::WaitAndPoll(std::chrono::milliseconds timeout) {
  if (!port_.WaitReadable(timeout)) return false;
  Poll();
  return true;
}

std::size_t SerialMotorBoard::ReadEncoders(std::vector<EncoderSample>* out) {
  Poll();
  const std::size_t n = encoder_queue_.size();
  out->insert(out->end(), encoder_queue_.begin(), encoder_queue_.end());
  encoder_queue_.clear();
  return n;
}

std::size_t SerialMotorBoard::ReadGyro(std::vector<GyroSample>* out) {
  Poll();
  const std::size_t n = gyro_queue_.size();
  out->insert(out->end(), gyro_queue_.begin(), gyro_queue_.end());
  gyro_queue_.clear();
  return n;
}

std::vector<serial::Ack> SerialMotorBoard::TakeAcks() {
  Poll();
  std::vector<serial::Ack> out;
  out.swap(acks_);
  return out;
}

SerialKickerBoard::SerialKickerBoard(const std::string& device, int baud) : port_(device, baud) {}

void SerialKickerBoard::Kick(double strength, double lob_angle_rad, wisdom::Time /*stamp*/) {
  if (!(strength >= 0.0 && strength <= 1.0)) {
    throw std::invalid_argument("Kick: strength " + std::to_string(strength) +
                                " is outside [0, 1]");
  }
  if (!(lob_angle_rad >= 0.0)) throw std::invalid_argument("Kick: lob angle must be >= 0");
  serial::KickCommand m;
  m.sequence = ++sequence_;
  m.strength = strength;
  m.lob_angle_rad = lob_angle_rad;
  port_.Write(serial::Encode(serial::Pack(m)));
}

void SerialKickerBoard::SetBallHandler(bool engaged, double drum_rad_s, wisdom::Time /*stamp*/) {
  serial::BallHandlerSetting m;
  m.sequence = ++sequence_;
  m.engaged = engaged;
  m.drum_rad_s = drum_rad_s;
  port_.Write(serial::Encode(serial::Pack(m)));
}

void SerialKickerBoard::Poll() {
  rx_.clear();
  port_.ReadAvailable(&rx_);
  if (rx_.empty()) return;
  frames_.clear();
  parser_.Feed(rx_.data(), rx_.size(), &frames_);
  MoveParserErrors(&parser_, &errors_);
  for (const serial::Frame& f : frames_) {
    try {
      if (!HandleCommon(f, &acks_, &errors_, nullptr)) {
        errors_.push_back("kicker board sent " +
                          serial::FrameTypeName(static_cast<std::uint8_t>(f.type)) +
                          ", expected ACK, PONG or ERROR");
      }
    } catch (const serial::ProtocolError& e) {
      errors_.push_back(std::string("kicker board frame: ") + e.what());
    }
  }
}

bool SerialKickerBoard::WaitAndPoll(std::chrono::milliseconds timeout) {
  if (!port_.WaitReadable(timeout)) return false;
  Poll();
  return true;
}

std::vector<serial::Ack> SerialKickerBoard::TakeAcks() {
  Poll();
  std::vector<serial::Ack> out;
  out.swap(acks_);
  return out;
}

}  // namespace petrel::atlas
