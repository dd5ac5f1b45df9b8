#pragma once
/// @file
/// A camera that delivers images.

#include <optional>

#include "petrel/wisdom/device_messages.h"

namespace petrel::atlas {

/// Delivers images as wisdom::CameraFrame (the bus's own image type, so a frame
/// from the simulated world and one from a V4L2 device look the same).
/// Implementations: DdsCamera, VideoCaptureCamera.
class Camera {
 public:
  virtual ~Camera() = default;
  /// The newest frame not returned before, or nullopt if there is none yet.
  /// @throws std::runtime_error if the device failed.
  virtual std::optional<wisdom::CameraFrame> Grab() = 0;
};

}  // namespace petrel::atlas
