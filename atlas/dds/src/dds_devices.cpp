#include "petrel/atlas/dds_devices.h"

#include <stdexcept>
#include <string>

namespace petrel::atlas {
namespace {

comms::EndpointOptions Options(const DeviceAddress& a) {
  return {a.team, a.robot};
}

}  // namespace

DdsWheelMotors::DdsWheelMotors(comms::Participant& p, const DeviceAddress& a)
    : writer_(p.CreateWriter<wisdom::WheelVelocityCommand>(Options(a))) {}

void DdsWheelMotors::SetWheelVelocities(const std::array<double, 3>& wheel_rad_s,
                                        wisdom::Time stamp) {
  // A set point repeated is news only to the motor board's watchdog.
  if (sent_ && wheel_rad_s == last_ && stamp - last_stamp_ < kRepeat && stamp >= last_stamp_)
    return;
  sent_ = true;
  last_ = wheel_rad_s;
  last_stamp_ = stamp;
  wisdom::WheelVelocityCommand c;
  c.sequence = ++sequence_;
  c.stamp = stamp;
  c.wheel_rad_s = wheel_rad_s;
  writer_->Write(c);
}

DdsKicker::DdsKicker(comms::Participant& p, const DeviceAddress& a)
    : writer_(p.CreateWriter<wisdom::KickerCommand>(Options(a))) {}

void DdsKicker::Kick(double strength, double lob_angle_rad, wisdom::Time stamp) {
  if (!(strength >= 0.0 && strength <= 1.0)) {
    throw std::invalid_argument("Kick: strength " + std::to_string(strength) +
                                " is outside [0, 1]");
  }
  if (!(lob_angle_rad >= 0.0)) throw std::invalid_argument("Kick: lob angle must be >= 0");
  wisdom::KickerCommand c;
  c.sequence = ++sequence_;
  c.stamp = stamp;
  c.strength = strength;
  c.lob_angle_rad = lob_angle_rad;
  writer_->Write(c);
}

DdsBallHandler::DdsBallHandler(comms::Participant& p, const DeviceAddress& a)
    : writer_(p.CreateWriter<wisdom::BallHandlerCommand>(Options(a))) {}

void DdsBallHandler::SetBallHandler(bool engaged, double drum_rad_s, wisdom::Time stamp) {
  if (sent_ && engaged == engaged_ && drum_rad_s == drum_) return;
  wisdom::BallHandlerCommand c;
  c.sequence = ++sequence_;
  c.stamp = stamp;
  c.engaged = engaged;
  c.drum_rad_s = drum_rad_s;
  writer_->Write(c);
  sent_ = true;
  engaged_ = engaged;
  drum_ = drum_rad_s;
}

DdsOdometry::DdsOdometry(comms::Participant& p, const DeviceAddress& a)
    : reader_(p.CreateReader<wisdom::OdometryReading>(Options(a))) {}

void DdsOdometry::Poll() {
  scratch_.clear();
  reader_->Take(&scratch_);
  for (const wisdom::OdometryReading& o : scratch_) {
    encoders_.push_back({o.stamp, o.ticks});
    gyro_.push_back({o.stamp, o.gyro_rad_s});
    battery_ = o.battery_percent;
  }
}

double DdsOdometry::BatteryLevel() {
  return battery_;  // as of the last ReadEncoders / ReadGyro (the body reads those first)
}

std::size_t DdsOdometry::ReadEncoders(std::vector<EncoderSample>* out) {
  Poll();
  const std::size_t n = encoders_.size();
  out->insert(out->end(), encoders_.begin(), encoders_.end());
  encoders_.clear();
  return n;
}

std::size_t DdsOdometry::ReadGyro(std::vector<GyroSample>* out) {
  Poll();
  const std::size_t n = gyro_.size();
  out->insert(out->end(), gyro_.begin(), gyro_.end());
  gyro_.clear();
  return n;
}

DdsCamera::DdsCamera(comms::Participant& p, const DeviceAddress& a)
    : reader_(p.CreateReader<wisdom::CameraFrame>(Options(a))) {}

std::optional<wisdom::CameraFrame> DdsCamera::Grab() {
  return reader_->TakeLatest();
}

DdsDetectionSource::DdsDetectionSource(comms::Participant& p, const DeviceAddress& a)
    : reader_(p.CreateReader<wisdom::CameraDetections>(Options(a))) {}

std::optional<wisdom::CameraDetections> DdsDetectionSource::Poll() {
  return reader_->TakeLatest();
}

DdsDevices::DdsDevices(comms::Participant& p, const DeviceAddress& a)
    : motors(p, a),
      kicker(p, a),
      ball_handler(p, a),
      odometry(p, a),
      camera(p, a),
      detections(p, a) {}

SimClockFollower::SimClockFollower(comms::Participant& p) : SimClockFollower(p, nullptr) {}

SimClockFollower::SimClockFollower(comms::Participant& p, wisdom::ManualClock* clock)
    : reader_(p.CreateReader<comms::SimClockTick>()),
      done_(p.CreateWriter<comms::SimTickDone>()),
      clock_(clock != nullptr ? clock : &own_clock_) {}

void SimClockFollower::Done(wisdom::Time t, std::uint64_t ticks) {
  done_->Write(comms::SimTickDone{t, ticks});
}

bool SimClockFollower::Update() {
  scratch_.clear();
  received_ += reader_->Take(&scratch_);
  const wisdom::Time before = clock_->Now();
  for (const comms::SimClockTick& t : scratch_) {
    if (t.sim_time >= clock_->Now()) {
      clock_->Set(t.sim_time);
      last_ = t;
    }
  }
  return clock_->Now() != before;
}

}  // namespace petrel::atlas
