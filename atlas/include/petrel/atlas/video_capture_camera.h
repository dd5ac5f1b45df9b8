#pragma once
/// @file
/// A real camera through OpenCV's VideoCapture: a V4L2 device or a video file.

#include <memory>
#include <string>

#include "petrel/atlas/camera.h"
#include "petrel/wisdom/clock.h"

namespace petrel::atlas {

/// How a source is read.
struct VideoCaptureOptions {
  int width = 0;   ///< requested from a device (0: its default)
  int height = 0;  ///< requested from a device (0: its default)
  /// A device is read by a thread of its own and Grab() returns its newest
  /// frame without waiting (a control loop never blocks on the camera). False:
  /// Grab() reads the device itself (tests, tools).
  bool device_thread = true;
  /// A video file is delivered at this many frames per second of the clock, as
  /// a camera would (0: the file's own rate; as fast as Grab() is called if the
  /// file has none). Negative: as fast as Grab() is called.
  double file_fps = -1.0;
  bool loop = false;  ///< a video file starts again at its end
};

/// Grabs frames from a V4L2 device ("/dev/video0" or "0") or a video file.
/// Frames are delivered as "bgr8" CameraFrames stamped with @p clock.
class VideoCaptureCamera final : public Camera {
 public:
  /// Opens @p source: a number or "/dev/videoN" opens that V4L2 device, anything
  /// else is a file path. @throws std::runtime_error naming the source if it
  /// cannot be opened. @p clock must outlive this.
  VideoCaptureCamera(const std::string& source, const wisdom::Clock& clock,
                     const VideoCaptureOptions& options = {});
  ~VideoCaptureCamera() override;

  /// The next frame not returned before; nullopt when none is due yet (a paced
  /// file, a device thread with nothing new) or at the end of a file that does
  /// not loop. @throws std::runtime_error if a device stops delivering.
  std::optional<wisdom::CameraFrame> Grab() override;

  const std::string& source() const { return source_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string source_;
  const wisdom::Clock& clock_;
  VideoCaptureOptions options_;
  std::uint64_t sequence_ = 0;
  bool is_device_ = false;
};

}  // namespace petrel::atlas
