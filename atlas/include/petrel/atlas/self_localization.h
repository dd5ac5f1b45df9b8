#pragma once
/// @file
/// Self-localization: a Kalman filter on the pose (x, y, theta) whose
/// prediction is odometry and whose correction matches line points seen by the
/// camera against the field's markings (the "perfect match" idea of Lauer et
/// al., 2005): the pose that puts the seen points on painted lines, found by a
/// robust Gauss-Newton search around the prediction with the prediction's
/// covariance as prior. It tracks from a known start pose; it does not solve
/// global localization (the field is symmetric).

#include <Eigen/Core>
#include <vector>

#include "petrel/atlas/field_line_model.h"
#include "petrel/atlas/odometry.h"
#include "petrel/wisdom/device_messages.h"
#include "petrel/wisdom/geometry.h"

namespace petrel::atlas {

/// Noise model and tuning of the filter.
struct LocalizationParams {
  double line_point_sigma = 0.06;  ///< one line point's error across the line [m]
  double cauchy_scale = 0.20;      ///< robust weight 1 / (1 + (d / scale)^2) [m]
  int reference_points = 20;       ///< points beyond this share their information (correlation)
  int min_line_points = 6;         ///< fewer points: no correction
  int iterations = 6;
  double odometry_noise_per_m = 0.03;  ///< translation stddev per metre driven
  double odometry_noise_rad_per_rad = 0.02;
  double odometry_noise_rad_per_m = 0.01;
  double max_range = 5.0;  ///< line points further are ignored [m]
};

/// Tracks the robot's pose in the field frame.
class SelfLocalization {
 public:
  SelfLocalization(const wisdom::FieldGeometry& field, const LocalizationParams& params = {});

  /// Starts from @p pose with standard deviations @p sigma_xy [m], @p sigma_theta [rad].
  void Reset(const wisdom::Pose2D& pose, double sigma_xy = 0.05, double sigma_theta = 0.03);
  /// Moves the estimate by an odometry increment and grows its covariance.
  void Predict(const OdometryIncrement& increment);
  /// Corrects with the line points among @p detections (robot-relative).
  /// Returns how many points were used (0: no correction).
  int Correct(const std::vector<wisdom::Detection>& detections);

  const wisdom::Pose2D& pose() const { return pose_; }
  const Eigen::Matrix3d& covariance() const { return covariance_; }
  /// Covariance in the bus's row-major layout.
  wisdom::PoseCovariance covariance_array() const;
  /// Mean |distance to the nearest line| of the last correction's points [m].
  double last_residual() const { return last_residual_; }

 private:
  FieldLineModel lines_;
  LocalizationParams params_;
  wisdom::Pose2D pose_;
  Eigen::Matrix3d covariance_;
  double last_residual_ = 0.0;
  std::vector<Eigen::Vector2d> points_;
};

}  // namespace petrel::atlas
