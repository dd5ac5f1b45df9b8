#include "boards.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace petrel::board_emulator {

namespace serial = atlas::serial;
using json = nlohmann::ordered_json;

namespace {

json Array3(const std::array<double, 3>& v, int decimals) {
  return json::array({Round(v[0], decimals), Round(v[1], decimals), Round(v[2], decimals)});
}

json PoseJson(const wisdom::Pose2D& p) {
  return json::array({Round(p.x, 6), Round(p.y, 6), Round(p.theta, 6)});
}

std::uint16_t Get16(const std::vector<std::uint8_t>& p, std::size_t at) {
  return static_cast<std::uint16_t>(p[at] | (p[at + 1] << 8));
}

}  // namespace

double Round(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(v * scale) / scale;
}

//------------------------------------------- Board ------------------------------------------------

Board::Board(std::string name, std::uint8_t firmware_version, EventSink sink)
    : name_(std::move(name)), firmware_version_(firmware_version), sink_(std::move(sink)) {}

void Board::Emit(json event) const {
  if (sink_) sink_(event);
}

void Board::Send(const serial::Frame& frame, std::vector<std::uint8_t>* out) const {
  const std::vector<std::uint8_t> bytes = serial::Encode(frame);
  out->insert(out->end(), bytes.begin(), bytes.end());
}

void Board::ProtocolError(double t_s, const std::string& what, bool error_frame) {
  ++protocol_errors_;
  Emit({{"event", "protocol_error"},
        {"t_s", Round(t_s, 6)},
        {"board", name_},
        {"error", what},
        {"error_frame", error_frame}});
}

void Board::Receive(const std::uint8_t* data, std::size_t size, double t_s,
                    std::vector<std::uint8_t>* reply) {
  // Byte by byte, so that the log tells frames and problems in stream order
  // (a read returns many of both at once; the parser reports each separately).
  for (std::size_t i = 0; i < size; ++i) {
    frames_.clear();
    parser_.Feed(data + i, 1, &frames_);
    // Each skipped run and each bad header or CRC is reported once; a firmware
    // has no one to tell but its log, so these get no ERROR frame.
    for (const std::string& e : parser_.TakeErrors()) ProtocolError(t_s, e, false);
    for (const serial::Frame& f : frames_) HandleFrame(f, t_s, reply);
  }
}

void Board::HandleFrame(const serial::Frame& f, double t_s, std::vector<std::uint8_t>* reply) {
  const auto type = static_cast<std::uint8_t>(f.type);
  if (f.type == serial::FrameType::kPing) {
    const std::uint16_t sequence = Get16(f.payload, 0);
    ++pings_;
    Emit({{"event", "ping"}, {"t_s", Round(t_s, 6)}, {"board", name_}, {"seq", sequence}});
    Send(serial::PackPong(sequence, firmware_version_), reply);
    return;
  }
  try {
    if (Handle(f, t_s, reply)) return;
    // A frame for the other board (or a board-to-host type): the host is
    // talking to the wrong port, which it should hear about.
    const std::string text = serial::FrameTypeName(type) + " is not a " + name_ + " board command";
    ProtocolError(t_s, text + ", expected " + Commands(), true);
    Send(serial::PackError(kErrorWrongBoard, text), reply);  // fits the 63 bytes of text
  } catch (const serial::ProtocolError& e) {
    // e.what() names the payload byte; the ERROR frame keeps its first 63 bytes.
    ProtocolError(t_s, e.what(), true);
    Send(serial::PackError(kErrorBadPayload, e.what()), reply);
  }
}

//----------------------------------------- MotorBoard ---------------------------------------------

MotorBoard::MotorBoard(const MotorBoardOptions& options, EventSink sink)
    : Board("motor", options.firmware_version, std::move(sink)),
      options_(options),
      kinematics_(options.base),
      period_(1.0 / options.odometry_hz),
      pose_(options.start_pose) {
  if (!(options.odometry_hz > 0.0) || !std::isfinite(options.odometry_hz)) {
    throw std::invalid_argument("MotorBoard: odometry rate must be positive");
  }
  if (!(options.watchdog_s > 0.0)) {
    throw std::invalid_argument("MotorBoard: watchdog time must be positive");
  }
  if (!(options.ticks_per_wheel_rad > 0.0)) {
    throw std::invalid_argument("MotorBoard: ticks per wheel radian must be positive");
  }
}

std::array<std::int32_t, 3> MotorBoard::ticks() const {
  std::array<std::int32_t, 3> out{};
  for (std::size_t i = 0; i < 3; ++i) {
    // The firmware's counters are 32-bit and wrap; the host unwraps them.
    const auto count = std::llround(wheel_angle_[i] * options_.ticks_per_wheel_rad);
    out[i] = static_cast<std::int32_t>(static_cast<std::uint32_t>(count));
  }
  return out;
}

double MotorBoard::yaw_rate() const {
  return kinematics_.TwistFromWheels({wheels_[0], wheels_[1], wheels_[2]}).wz;
}

void MotorBoard::Integrate(double t_s) {
  while (t_s > now_) {
    // The watchdog splits the interval: full speed up to its deadline, still after.
    const double deadline = last_command_ + options_.watchdog_s;
    const bool stops = commanded_ && deadline <= t_s;
    const double until = stops ? std::max(deadline, now_) : t_s;
    const double dt = until - now_;
    for (std::size_t i = 0; i < 3; ++i) wheel_angle_[i] += wheels_[i] * dt;
    // The twist is constant over the interval: integrate along the arc exactly.
    const atlas::BodyTwist v = kinematics_.TwistFromWheels({wheels_[0], wheels_[1], wheels_[2]});
    const double turn = v.wz * dt;
    double dx = v.vx * dt, dy = v.vy * dt;
    if (std::abs(turn) > 1e-9) {
      const double s = std::sin(turn), c = std::cos(turn);
      dx = (v.vx * s - v.vy * (1.0 - c)) / v.wz;
      dy = (v.vx * (1.0 - c) + v.vy * s) / v.wz;
    }
    const double ct = std::cos(pose_.theta), st = std::sin(pose_.theta);
    pose_.x += ct * dx - st * dy;
    pose_.y += st * dx + ct * dy;
    pose_.theta = wisdom::WrapAngle(pose_.theta + turn);
    now_ = until;
    if (stops) {
      wheels_ = {0.0, 0.0, 0.0};
      commanded_ = false;
      ++watchdog_stops_;
      Emit({{"event", "watchdog"},
            {"t_s", Round(until, 6)},
            {"silent_s", options_.watchdog_s},
            {"pose", PoseJson(pose_)}});
    }
  }
}

void MotorBoard::AdvanceTo(double t_s, std::vector<std::uint8_t>* out) {
  Integrate(t_s);
  if (options_.battery_percent && t_s + 1e-9 >= next_battery_) {
    serial::Battery b;
    b.percent = *options_.battery_percent;
    b.volts = b.percent < 0.0 ? 0.0 : 22.0 + 3.2 * b.percent / 100.0;  // a 24 V pack's range
    Send(serial::Pack(b), out);
    ++battery_frames_;
    next_battery_ = t_s + 1.0;
  }
  if (t_s + 1e-9 < next_odometry_) return;
  serial::Odometry o;
  // Board time in microseconds since start; the 32-bit counter wraps (71 min).
  o.board_time_us = static_cast<std::uint32_t>(std::llround(now_ * 1e6));
  o.ticks = ticks();
  o.gyro_rad_s = yaw_rate();
  Send(serial::Pack(o), out);
  ++odometry_frames_;
  next_odometry_ += period_;
  // After a stall (the process was not scheduled) resume the rhythm from now
  // instead of sending a burst of frames the host would stamp alike.
  if (next_odometry_ <= t_s) next_odometry_ = t_s + period_;
}

double MotorBoard::NextDeadline() const {
  const double next =
      options_.battery_percent ? std::min(next_odometry_, next_battery_) : next_odometry_;
  return commanded_ ? std::min(next, last_command_ + options_.watchdog_s) : next;
}

bool MotorBoard::Handle(const serial::Frame& frame, double t_s, std::vector<std::uint8_t>* reply) {
  if (frame.type != serial::FrameType::kSetWheelSpeeds) return false;
  const serial::SetWheelSpeeds m = serial::UnpackSetWheelSpeeds(frame);
  Integrate(t_s);  // the old set points turned the wheels until now
  ++wheel_commands_;
  std::array<double, 3> applied{};
  bool saturated = false;
  const double limit = options_.base.max_wheel_rad_s;
  for (std::size_t i = 0; i < 3; ++i) {
    applied[i] = std::clamp(m.wheel_rad_s[i], -limit, limit);
    saturated = saturated || applied[i] != m.wheel_rad_s[i];
  }
  const bool changed = applied != wheels_;
  wheels_ = applied;
  last_command_ = std::max(t_s, now_);
  commanded_ = true;
  if (options_.ack_wheels) {
    Send(serial::Pack(serial::Ack{m.sequence, static_cast<std::uint8_t>(frame.type),
                                  serial::Ack::Status::kApplied}),
         reply);
  }
  if (changed || !options_.quiet_wheels) {
    json e = {{"event", "wheels"},
              {"t_s", Round(t_s, 6)},
              {"seq", m.sequence},
              {"n", wheel_commands_},
              {"wheel_rad_s", Array3(m.wheel_rad_s, 2)},
              {"pose", PoseJson(pose_)}};
    if (saturated) e["saturated_to"] = Array3(applied, 2);
    Emit(std::move(e));
  }
  return true;
}

//----------------------------------------- KickerBoard --------------------------------------------

KickerBoard::KickerBoard(const KickerBoardOptions& options, EventSink sink)
    : Board("kicker", options.firmware_version, std::move(sink)), options_(options) {
  if (!(options.recharge_s >= 0.0)) {
    throw std::invalid_argument("KickerBoard: recharge time must not be negative");
  }
}

bool KickerBoard::Handle(const serial::Frame& frame, double t_s, std::vector<std::uint8_t>* reply) {
  const auto type = static_cast<std::uint8_t>(frame.type);
  if (frame.type == serial::FrameType::kKick) {
    const serial::KickCommand k = serial::UnpackKick(frame);
    // The capacitors need recharge_s after a kick; until then the firmware
    // refuses with status 2 and the host tries again later.
    const bool charging = t_s < charged_at_;
    if (charging) {
      ++kicks_refused_;
    } else {
      ++kicks_;
      charged_at_ = t_s + options_.recharge_s;
    }
    const auto status = charging ? serial::Ack::Status::kCharging : serial::Ack::Status::kApplied;
    Send(serial::Pack(serial::Ack{k.sequence, type, status}), reply);
    Emit({{"event", "kick"},
          {"t_s", Round(t_s, 6)},
          {"seq", k.sequence},
          {"strength", Round(k.strength, 3)},
          {"lob_rad", Round(k.lob_angle_rad, 2)},
          {"status", charging ? "charging" : "applied"}});
    return true;
  }
  if (frame.type == serial::FrameType::kBallHandler) {
    const serial::BallHandlerSetting h = serial::UnpackBallHandler(frame);
    ++handler_settings_;
    engaged_ = h.engaged;
    drum_rad_s_ = h.drum_rad_s;
    Send(serial::Pack(serial::Ack{h.sequence, type, serial::Ack::Status::kApplied}), reply);
    Emit({{"event", "ball_handler"},
          {"t_s", Round(t_s, 6)},
          {"seq", h.sequence},
          {"engaged", h.engaged},
          {"drum_rad_s", Round(h.drum_rad_s, 2)}});
    return true;
  }
  return false;
}

}  // namespace petrel::board_emulator
