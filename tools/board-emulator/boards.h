#pragma once
/// @file
/// The firmware side of the serial protocol (docs/serial-protocol.md), without
/// any device: a motor board and a kicker board that take the host's bytes and
/// a time, and return the bytes a real board would send back. Time is passed
/// in explicitly (seconds since the emulator started), so the behaviour is
/// deterministic and unit-testable; main.cpp feeds them from pseudo-terminals
/// and the monotonic clock.

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "petrel/atlas/odometry.h"
#include "petrel/atlas/omni_kinematics.h"
#include "petrel/atlas/serial_protocol.h"
#include "petrel/wisdom/geometry.h"

namespace petrel::board_emulator {

/// A log event: "event" first, then "t_s" and the rest, in that order.
using Json = nlohmann::ordered_json;
/// Receives every log event.
using EventSink = std::function<void(const Json&)>;

/// ERROR frame codes the emulated boards send.
inline constexpr std::uint8_t kErrorWrongBoard = 1;  ///< a frame type this board does not take
inline constexpr std::uint8_t kErrorBadPayload = 2;  ///< a known frame whose payload is invalid

/// What both boards share: the stream parser, PING/PONG, the ERROR reply to a
/// frame that belongs to the other board, and logging of malformed bytes.
class Board {
 public:
  /// @p name is "motor" or "kicker" (the "board" field of log lines).
  Board(std::string name, std::uint8_t firmware_version, EventSink sink);
  virtual ~Board() = default;
  Board(const Board&) = delete;
  Board& operator=(const Board&) = delete;

  /// Consumes @p size bytes the host sent, received at @p t_s; appends every
  /// reply (ACK, PONG, ERROR) to @p reply. Never throws on bad input: each
  /// problem is one "protocol_error" event.
  void Receive(const std::uint8_t* data, std::size_t size, double t_s,
               std::vector<std::uint8_t>* reply);
  /// Advances the board's own activity (motors, streams) to @p t_s; appends
  /// what it sends unasked to @p out. @pre @p t_s is not before the last call.
  virtual void AdvanceTo(double t_s, std::vector<std::uint8_t>* out) {
    (void)t_s;
    (void)out;
  }
  /// The next time AdvanceTo has something to do (infinity if never).
  virtual double NextDeadline() const { return std::numeric_limits<double>::infinity(); }

  const std::string& name() const { return name_; }
  /// Problems seen so far (parser errors and refused frames).
  int protocol_errors() const { return protocol_errors_; }
  int pings() const { return pings_; }

 protected:
  /// Handles a frame of a board-specific type; returns false if this board
  /// does not take @p frame's type. May throw serial::ProtocolError for a bad
  /// payload (answered with an ERROR frame).
  virtual bool Handle(const atlas::serial::Frame& frame, double t_s,
                      std::vector<std::uint8_t>* reply) = 0;
  /// The frame types this board takes, for the log line of a refused frame.
  virtual std::string Commands() const = 0;
  void Emit(Json event) const;
  void Send(const atlas::serial::Frame& frame, std::vector<std::uint8_t>* out) const;

 private:
  void HandleFrame(const atlas::serial::Frame& frame, double t_s, std::vector<std::uint8_t>* reply);
  void ProtocolError(double t_s, const std::string& what, bool error_frame);

  std::string name_;
  std::uint8_t firmware_version_;
  EventSink sink_;
  atlas::serial::FrameParser parser_;
  std::vector<atlas::serial::Frame> frames_;
  int protocol_errors_ = 0;
  int pings_ = 0;
};

struct MotorBoardOptions {
  double odometry_hz = 100.0;  ///< ODOMETRY frames per second
  double watchdog_s = 0.5;     ///< wheels stop after this long without SET_WHEEL_SPEEDS
  bool ack_wheels = false;     ///< answer every SET_WHEEL_SPEEDS with an ACK
  bool quiet_wheels = false;   ///< log a "wheels" event only when the set point changes
  std::uint8_t firmware_version = 1;
  /// The charge its BATTERY frames report, one a second from the start (the
  /// emulated body draws no current: it stays); 0..100, or -1 for unknown.
  /// nullopt: no BATTERY frames (a board without a battery monitor).
  std::optional<double> battery_percent;
  wisdom::Pose2D start_pose;  ///< of the emulated body, field frame
  atlas::BaseGeometry base;   ///< wheel layout, radius and the motors' speed limit
  /// Quadrature counts per wheel radian: the host's own constant (42000 per turn).
  double ticks_per_wheel_rad = atlas::OdometryParams{}.ticks_per_wheel_rad;
};

/// The motor board: wheel set points in, ODOMETRY out. The wheels turn exactly
/// at their set points (saturated at base.max_wheel_rad_s), changed the moment
/// a command arrives; the encoder counts are the integral of that, the gyro
/// the body's yaw rate by the omni kinematics, and the body pose is integrated
/// from the same twist.
class MotorBoard final : public Board {
 public:
  /// @throws std::invalid_argument if odometry_hz or watchdog_s is not positive
  /// or the geometry is invalid (as atlas::OmniKinematics does).
  MotorBoard(const MotorBoardOptions& options, EventSink sink);

  void AdvanceTo(double t_s, std::vector<std::uint8_t>* out) override;
  double NextDeadline() const override;

  /// The wheel speeds the motors turn at now [rad/s] (0 after the watchdog).
  const std::array<double, 3>& wheel_rad_s() const { return wheels_; }
  /// Cumulative counts as the board sends them (32-bit, wrapping).
  std::array<std::int32_t, 3> ticks() const;
  /// The emulated body pose (start_pose plus the integrated motion).
  const wisdom::Pose2D& pose() const { return pose_; }
  /// Yaw rate of the body now [rad/s] (what the gyro reads).
  double yaw_rate() const;
  int wheel_commands() const { return wheel_commands_; }
  int watchdog_stops() const { return watchdog_stops_; }
  int odometry_frames() const { return odometry_frames_; }
  int battery_frames() const { return battery_frames_; }

 protected:
  bool Handle(const atlas::serial::Frame& frame, double t_s,
              std::vector<std::uint8_t>* reply) override;
  std::string Commands() const override { return "SET_WHEEL_SPEEDS or PING"; }

 private:
  // Turns the wheels at their current speeds from now_ to t_s.
  void Integrate(double t_s);

  MotorBoardOptions options_;
  atlas::OmniKinematics kinematics_;
  double period_;
  double now_ = 0.0;
  double next_odometry_ = 0.0;
  double next_battery_ = 0.0;
  int battery_frames_ = 0;
  double last_command_ = 0.0;
  bool commanded_ = false;  // set points are live (not stopped by the watchdog)
  std::array<double, 3> wheels_{};
  std::array<double, 3> wheel_angle_{};  // integrated [rad]
  wisdom::Pose2D pose_;
  int wheel_commands_ = 0;
  int watchdog_stops_ = 0;
  int odometry_frames_ = 0;
};

struct KickerBoardOptions {
  double recharge_s = 2.0;  ///< KICK is answered "charging" this long after a kick
  std::uint8_t firmware_version = 1;
};

/// The kicker board: KICK (ACK applied, or charging while the capacitors
/// recharge) and BALL_HANDLER (ACK applied).
class KickerBoard final : public Board {
 public:
  /// @throws std::invalid_argument if recharge_s is negative.
  KickerBoard(const KickerBoardOptions& options, EventSink sink);

  int kicks() const { return kicks_; }
  int kicks_refused() const { return kicks_refused_; }
  int handler_settings() const { return handler_settings_; }
  bool engaged() const { return engaged_; }
  double drum_rad_s() const { return drum_rad_s_; }

 protected:
  bool Handle(const atlas::serial::Frame& frame, double t_s,
              std::vector<std::uint8_t>* reply) override;
  std::string Commands() const override { return "KICK, BALL_HANDLER or PING"; }

 private:
  KickerBoardOptions options_;
  double charged_at_ = 0.0;  // a kick before this time is refused
  int kicks_ = 0;
  int kicks_refused_ = 0;
  int handler_settings_ = 0;
  bool engaged_ = false;
  double drum_rad_s_ = 0.0;
};

/// @p v rounded to @p decimals places, so log lines stay short and readable.
double Round(double v, int decimals);

}  // namespace petrel::board_emulator
