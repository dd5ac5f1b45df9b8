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
#include "petrel/atlas/battery_gauge.h"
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

/// WheelVelocityCommand out: every change at once, and the same set point
/// again every kRepeat for the motor board's 500 ms watchdog (a robot standing
/// still sends 10 a second, not 50).
class DdsWheelMotors final : public WheelMotors {
 public:
  static constexpr wisdom::Duration kRepeat = std::chrono::milliseconds(100);
  DdsWheelMotors(comms::Participant& participant, const DeviceAddress& address);
  void SetWheelVelocities(const std::array<double, 3>& wheel_rad_s, wisdom::Time stamp) override;
  comms::Writer<wisdom::WheelVelocityCommand>& writer() { return *writer_; }

 private:
  std::unique_ptr<comms::Writer<wisdom::WheelVelocityCommand>> writer_;
  std::uint64_t sequence_ = 0;
  bool sent_ = false;
  std::array<double, 3> last_{};
  wisdom::Time last_stamp_{0};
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

/// OdometryReading in: the motor board's encoders and gyro, one topic as on
/// the board's serial line (its ODOMETRY frame), so one sample carries both;
/// and the battery's charge, which the sample carries too.
class DdsOdometry final : public WheelEncoders, public Gyro, public BatteryGauge {
 public:
  DdsOdometry(comms::Participant& participant, const DeviceAddress& address);
  std::size_t ReadEncoders(std::vector<EncoderSample>* out) override;
  std::size_t ReadGyro(std::vector<GyroSample>* out) override;
  double BatteryLevel() override;
  comms::Reader<wisdom::OdometryReading>& reader() { return *reader_; }

 private:
  void Poll();
  std::unique_ptr<comms::Reader<wisdom::OdometryReading>> reader_;
  std::vector<wisdom::OdometryReading> scratch_;
  std::vector<EncoderSample> encoders_;
  std::vector<GyroSample> gyro_;
  double battery_ = -1.0;  // wisdom::kBatteryUnknown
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
  DdsOdometry odometry;  ///< the encoders and the gyro
  DdsCamera camera;
  DdsDetectionSource detections;
};

/// Follows the world's SimClockTick: a robot process run against the simulator
/// reads its time from clock() (a ManualClock), so it runs as fast as the world.
/// It answers with SimTickDone in the robot's device partition, which
/// simworld's lockstep gate waits for (docs/sim.md).
class SimClockFollower {
 public:
  explicit SimClockFollower(comms::Participant& participant);
  /// Moves @p clock (which must outlive it) rather than a clock of its own:
  /// for a participant created before it that must run on the sim clock too
  /// (ParticipantConfig::clock: injected delays in sim seconds).
  SimClockFollower(comms::Participant& participant, wisdom::ManualClock* clock);
  /// Applies every tick received; returns true if the clock moved.
  bool Update();
  /// Ticks received so far (a world that waits in lockstep repeats its last).
  std::uint64_t received() const { return received_; }
  /// Tells the world this robot is done with sim time @p t (it ticked at @p t
  /// if a tick was due and sent what the tick commands); @p ticks: its control
  /// ticks so far.
  void Done(wisdom::Time t, std::uint64_t ticks);
  const wisdom::ManualClock& clock() const { return *clock_; }
  /// The last tick applied (step 0 before any).
  const comms::SimClockTick& last_tick() const { return last_; }
  comms::Reader<comms::SimClockTick>& reader() { return *reader_; }

 private:
  std::unique_ptr<comms::Reader<comms::SimClockTick>> reader_;
  std::unique_ptr<comms::Writer<comms::SimTickDone>> done_;
  wisdom::ManualClock own_clock_;
  wisdom::ManualClock* clock_;
  comms::SimClockTick last_;
  std::uint64_t received_ = 0;
  std::vector<comms::SimClockTick> scratch_;
};

}  // namespace petrel::atlas
