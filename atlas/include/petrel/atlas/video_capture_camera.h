#pragma once
/// @file
/// A real camera through OpenCV's VideoCapture: a V4L2 device or a video file.

#include <memory>
#include <string>

#include "petrel/atlas/camera.h"
#include "petrel/wisdom/clock.h"

namespace petrel::atlas {

/// Grabs frames from a V4L2 device ("/dev/video0" or "0") or a video file.
/// Frames are delivered as "bgr8" CameraFrames stamped with @p clock.
class VideoCaptureCamera final : public Camera {
 public:
  /// Opens @p source: a number or "/dev/videoN" opens that V4L2 device, anything
  /// else is a file path. @p width / @p height (if > 0) are requested from a
  /// device. @throws std::runtime_error naming the source if it cannot be opened.
  VideoCaptureCamera(const std::string& source, const wisdom::Clock& clock, int width = 0,
                     int height = 0);
  ~VideoCaptureCamera() override;

  /// The next frame; nullopt at the end of a file. @throws std::runtime_error if
  /// a device stops delivering.
  std::optional<wisdom::CameraFrame> Grab() override;

  const std::string& source() const { return source_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string source_;
  const wisdom::Clock& clock_;
  std::uint64_t sequence_ = 0;
  bool is_device_ = false;
};

}  // namespace petrel::atlas
