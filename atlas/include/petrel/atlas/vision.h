#pragma once
/// @file
/// OpenCV vision: the orange ball, black robots and white line points in a
/// camera frame, as measurements relative to the robot through a CameraModel.

#include <memory>

#include "petrel/atlas/camera_model.h"
#include "petrel/atlas/range_calibration.h"
#include "petrel/wisdom/device_messages.h"

namespace petrel::atlas {

/// Colour classes (OpenCV HSV: H in [0, 180), S and V in [0, 255]) and the
/// geometry vision assumes.
struct VisionParams {
  int ball_h_min = 4;
  int ball_h_max = 22;
  int ball_s_min = 150;
  int ball_v_min = 90;
  int dark_v_max = 40;    ///< robots are black
  int marker_h_min = 80;  ///< robots' team markers belong to them: cyan...
  int marker_h_max = 105;
  int marker2_h_min = 135;  ///< ... and magenta
  int marker2_h_max = 170;
  int marker_s_min = 120;
  int marker_v_min = 80;
  int white_s_max = 60;
  int white_v_min = 160;
  int min_ball_pixels = 2;
  int min_obstacle_pixels = 25;
  double ball_radius = 0.11;      ///< the ball's centre is this high [m]
  double obstacle_radius = 0.24;  ///< robots' radius, added to their near edge [m]
  double max_range = 5.0;         ///< nothing further is reported [m]
  int line_columns = 106;         ///< image columns scanned for line points (evenly spread)
  double line_width = 0.125;      ///< painted line width [m]
  double self_radius = 0.27;      ///< own body (masked out): radius [m]
  double self_height = 0.33;      ///< ... and height [m]
  /// Range corrections fitted against the simulator's ground truth for the
  /// default PanoramicCameraModel at 320 x 240 (docs/atlas.md, "Vision").
  RangeCalibration calibration = DefaultCalibration();
  static RangeCalibration DefaultCalibration();
};

/// Finds the ball, obstacles and line points in frames of one camera.
class Vision {
 public:
  /// @throws std::invalid_argument if @p camera is null.
  explicit Vision(std::shared_ptr<const CameraModel> camera, const VisionParams& params = {});
  ~Vision();
  Vision(const Vision&) = delete;
  Vision& operator=(const Vision&) = delete;

  /// Detections of @p frame ("rgb8" or "bgr8", the camera model's size), stamped
  /// like the frame: at most one ball (the largest orange blob), every obstacle,
  /// and line points. Ranges are calibrated.
  /// @throws std::invalid_argument naming the expected size or encoding.
  wisdom::CameraDetections Detect(const wisdom::CameraFrame& frame);

  const VisionParams& params() const { return params_; }
  void set_calibration(const RangeCalibration& c) { params_.calibration = c; }
  const CameraModel& camera() const { return *camera_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::shared_ptr<const CameraModel> camera_;
  VisionParams params_;
};

}  // namespace petrel::atlas
