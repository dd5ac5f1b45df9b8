#pragma once
/// @file
/// Vision on a camera as a DetectionSource: rendered or real frames go through
/// the same perception interface as the synthetic camera's detections.

#include "petrel/atlas/camera.h"
#include "petrel/atlas/detection_source.h"
#include "petrel/atlas/vision.h"

namespace petrel::atlas {

/// Grabs the newest frame of a camera and runs vision on it.
class VisionDetectionSource final : public DetectionSource {
 public:
  /// Both must outlive this object.
  VisionDetectionSource(Camera& camera, Vision& vision) : camera_(camera), vision_(vision) {}
  std::optional<wisdom::CameraDetections> Poll() override {
    std::optional<wisdom::CameraFrame> frame = camera_.Grab();
    if (!frame) return std::nullopt;
    return vision_.Detect(*frame);
  }

 private:
  Camera& camera_;
  Vision& vision_;
};

}  // namespace petrel::atlas
