#pragma once
/// @file
/// The perception interface: what a camera saw, as relative measurements.

#include <optional>

#include "petrel/wisdom/device_messages.h"

namespace petrel::atlas {

/// Where fusion takes its camera measurements from. Both camera modes feed it:
/// DdsDetectionSource (the world's synthetic camera publishes detections) and
/// VisionDetectionSource (OpenCV vision on rendered or real frames).
class DetectionSource {
 public:
  virtual ~DetectionSource() = default;
  /// The newest detections not returned before, or nullopt if none arrived.
  virtual std::optional<wisdom::CameraDetections> Poll() = 0;
};

}  // namespace petrel::atlas
