#pragma once
/// @file
/// The device vocabulary: what the motor, kicker and ball-handler boards take
/// and what the encoders, gyro and camera give, as plain data. atlas reads and
/// writes these; comms carries them as DDS topics (the simulated world serves
/// exactly these, so robot code cannot tell it from hardware), and none of them
/// needs DDS.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "petrel/wisdom/clock.h"

namespace petrel::wisdom {

/// Angular velocity set points of the three omni wheels [rad/s].
struct WheelVelocityCommand {
  std::uint64_t sequence = 0;
  Time stamp{0};
  std::array<double, 3> wheel_rad_s{};
  friend bool operator==(const WheelVelocityCommand& a, const WheelVelocityCommand& b) {
    return a.sequence == b.sequence && a.stamp == b.stamp && a.wheel_rad_s == b.wheel_rad_s;
  }
};

/// Fire the kicker once.
struct KickerCommand {
  std::uint64_t sequence = 0;
  Time stamp{0};
  double strength = 0.0;       ///< in [0, 1] of the full impulse
  double lob_angle_rad = 0.0;  ///< 0 for a flat kick
  friend bool operator==(const KickerCommand& a, const KickerCommand& b) {
    return a.sequence == b.sequence && a.stamp == b.stamp && a.strength == b.strength &&
           a.lob_angle_rad == b.lob_angle_rad;
  }
};

/// State of the rolling drum that holds the ball.
struct BallHandlerCommand {
  std::uint64_t sequence = 0;
  Time stamp{0};
  bool engaged = false;     ///< drum lowered onto the ball
  double drum_rad_s = 0.0;  ///< positive pulls the ball in
  friend bool operator==(const BallHandlerCommand& a, const BallHandlerCommand& b) {
    return a.sequence == b.sequence && a.stamp == b.stamp && a.engaged == b.engaged &&
           a.drum_rad_s == b.drum_rad_s;
  }
};

/// What the motor board reports in one ODOMETRY frame (docs/serial-protocol.md):
/// the three wheel encoders' cumulative quadrature counts and the rate gyro's
/// yaw rate, latched together; and the charge of the drive battery as the
/// board last measured it (its BATTERY frame).
struct OdometryReading {
  std::uint64_t sequence = 0;
  Time stamp{0};
  std::array<std::int64_t, 3> ticks{};  ///< cumulative counts per wheel
  double gyro_rad_s = 0.0;              ///< yaw rate, counter-clockwise [rad/s]
  double battery_percent = -1.0;        ///< 0..100; -1: not measured (kBatteryUnknown)
  friend bool operator==(const OdometryReading& a, const OdometryReading& b) {
    return a.sequence == b.sequence && a.stamp == b.stamp && a.ticks == b.ticks &&
           a.gyro_rad_s == b.gyro_rad_s && a.battery_percent == b.battery_percent;
  }
};

/// One camera image, row-major.
struct CameraFrame {
  std::uint64_t sequence = 0;
  Time stamp{0};
  int width = 0;
  int height = 0;
  std::string encoding = "rgb8";   ///< "rgb8", "bgr8" or "mono8"
  std::vector<std::uint8_t> data;  ///< width * height * channels bytes
  friend bool operator==(const CameraFrame& a, const CameraFrame& b) {
    return a.sequence == b.sequence && a.stamp == b.stamp && a.width == b.width &&
           a.height == b.height && a.encoding == b.encoding && a.data == b.data;
  }
};

/// What a detection is of.
enum class DetectionKind : std::uint8_t { kBall, kObstacle, kGoalPost, kLinePoint };

/// One object seen by a camera, relative to the robot.
struct Detection {
  DetectionKind kind = DetectionKind::kBall;
  double range_m = 0.0;      ///< from the robot centre
  double bearing_rad = 0.0;  ///< robot frame, counter-clockwise from ahead
  double confidence = 0.0;   ///< in [0, 1]
  friend bool operator==(const Detection& a, const Detection& b) {
    return a.kind == b.kind && a.range_m == b.range_m && a.bearing_rad == b.bearing_rad &&
           a.confidence == b.confidence;
  }
};

/// At most this many detections travel in one CameraDetections.
inline constexpr std::size_t kMaxDetections = 256;

/// What one camera frame showed, as relative measurements.
struct CameraDetections {
  std::uint64_t sequence = 0;
  Time stamp{0};
  std::vector<Detection> detections;
  friend bool operator==(const CameraDetections& a, const CameraDetections& b) {
    return a.sequence == b.sequence && a.stamp == b.stamp && a.detections == b.detections;
  }
};

}  // namespace petrel::wisdom
