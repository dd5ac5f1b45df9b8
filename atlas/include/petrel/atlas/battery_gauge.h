#pragma once
/// @file
/// The drive battery's charge, as the motor board measures it.

namespace petrel::atlas {

/// Reads the battery's charge. Implementations: DdsOdometry (the simulated
/// world's battery, carried in OdometryReading), SerialMotorBoard (the board's
/// BATTERY frame, docs/serial-protocol.md).
class BatteryGauge {
 public:
  virtual ~BatteryGauge() = default;
  /// The last measured charge in percent, 0..100, or wisdom::kBatteryUnknown
  /// (-1) while none has been measured.
  virtual double BatteryLevel() = 0;
};

}  // namespace petrel::atlas
