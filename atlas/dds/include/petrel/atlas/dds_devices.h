#pragma once
/// @file
/// The DDS drivers: every device interface over one robot's private device
/// partition (comms TopicScope::kDevices). The simulated world serves the other
/// end of these topics, and so can a hardware node, so robot code cannot tell
/// the two apart. Plus SimClockFollower, which makes a robot follow the world's
/// clock.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "petrel/atlas/ball_handler.h"
#include "petrel/atlas/camera.h"
#include "petrel/atlas/detection_source.h"
#include "petrel/atlas/gyro.h"
#include "petrel/atlas/kicker.h"
#include "petrel/atlas/wheel_encoders.h"
#include "petrel/atlas/wheel_motors.h"
#include "petrel/comms/participant.h"

namespace petrel::atlas {

/// Which robot's devices an endpoint addresses.
struct DeviceAddress {
  std::string team;  ///< empty: the participant's team
  int robot = -1;    ///< -1: the participant's robot
};

/// WheelVelocityCommand out.
class DdsWheelMotors final : public WheelMotors {
 public:
  DdsWheelMotors(comms::Participant& participant, const DeviceAddress& address);
  void SetWheelVelocities(const std::array<double, 3>& wheel_rad_s, wisdom::Time stamp) override;
  comms::Writer<wisdom::WheelVelocityCommand>& writer() { return *writer_; }

 private:
  std::unique_ptr<comms::Writer<wisdom::WheelVelocityCommand>> writer_;
  std::uint64_t sequence_ = 0;
};

/// KickerCommand out.
class DdsKicker final : public Kicker {
 public:
  DdsKicker(comms::Participant& participant, const DeviceAddress& address);
  void Kick(double strength, double lob_angle_rad, wisdom::Time stamp) override;
  comms::Writer<wisdom::KickerCommand>& writer() { return *writer_; }

 private:
  std::unique_ptr<comms::Writer<wisdom::KickerCommand>> writer_;
  std::uint64_t sequence_ = 0;
};

/// BallHandlerCommand out; only changes are sent (the topic keeps the last state).
class DdsBallHandler final : public BallHandler {
 public:
  DdsBallHandler(comms::Participant& participant, const DeviceAddress& address);
  void SetBallHandler(bool engaged, double drum_rad_s, wisdom::Time stamp) override;
  comms::Writer<wisdom::BallHandlerCommand>& writer() { return *writer_; }

 private:
  std::unique_ptr<comms::Writer<wisdom::BallHandlerCommand>> writer_;
  std::uint64_t sequence_ = 0;
  bool sent_ = false;
  bool engaged_ = false;
  double drum_ = 0.0;
};

/// EncoderTicks in.
class DdsWheelEncoders final : public WheelEncoders {
 public:
  DdsWheelEncoders(comms::Participant& participant, const DeviceAddress& address);
  std::size_t ReadEncoders(std::vector<EncoderSample>* out) override;
  comms::Reader<wisdom::EncoderTicks>& reader() { return *reader_; }

 private:
  std::unique_ptr<comms::Reader<wisdom::EncoderTicks>> reader_;
  std::vector<wisdom::EncoderTicks> scratch_;
};

/// GyroRate in.
class DdsGyro final : public Gyro {
 public:
  DdsGyro(comms::Participant& participant, const DeviceAddress& address);
  std::size_t ReadGyro(std::vector<GyroSample>* out) override;
  comms::Reader<wisdom::GyroRate>& reader() { return *reader_; }

 private:
  std::unique_ptr<comms::Reader<wisdom::GyroRate>> reader_;
  std::vector<wisdom::GyroRate> scratch_;
};

/// CameraFrame in.
class DdsCamera final : public Camera {
 public:
  DdsCamera(comms::Participant& participant, const DeviceAddress& address);
  std::optional<wisdom::CameraFrame> Grab() override;
  comms::Reader<wisdom::CameraFrame>& reader() { return *reader_; }

 private:
  std::unique_ptr<comms::Reader<wisdom::CameraFrame>> reader_;
};

/// CameraDetections in (the world's synthetic camera, or a remote vision node).
class DdsDetectionSource final : public DetectionSource {
 public:
  DdsDetectionSource(comms::Participant& participant, const DeviceAddress& address);
  std::optional<wisdom::CameraDetections> Poll() override;
  comms::Reader<wisdom::CameraDetections>& reader() { return *reader_; }

 private:
  std::unique_ptr<comms::Reader<wisdom::CameraDetections>> reader_;
};

/// Every DDS device driver of one robot, created together.
struct DdsDevices {
  DdsDevices(comms::Participant& participant, const DeviceAddress& address);
  DdsWheelMotors motors;
  DdsKicker kicker;
  DdsBallHandler ball_handler;
  DdsWheelEncoders encoders;
  DdsGyro gyro;
  DdsCamera camera;
  DdsDetectionSource detections;
};

/// Follows the world's SimClockTick: a robot process run against the simulator
/// reads its time from clock() (a ManualClock), so it runs as fast as the world.
class SimClockFollower {
 public:
  explicit SimClockFollower(comms::Participant& participant);
  /// Applies every tick received; returns true if the clock moved.
  bool Update();
  const wisdom::ManualClock& clock() const { return clock_; }
  /// The last tick applied (step 0 before any).
  const comms::SimClockTick& last_tick() const { return last_; }
  comms::Reader<comms::SimClockTick>& reader() { return *reader_; }

 private:
  std::unique_ptr<comms::Reader<comms::SimClockTick>> reader_;
  wisdom::ManualClock clock_;
  comms::SimClockTick last_;
  std::vector<comms::SimClockTick> scratch_;
};

}  // namespace petrel::atlas
