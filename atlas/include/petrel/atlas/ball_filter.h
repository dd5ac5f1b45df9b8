#pragma once
/// @file
/// Ball tracking: a Kalman filter on the ball's position and velocity in the
/// field frame, from the camera's relative detections and the robot's pose.

#include <Eigen/Core>

#include "petrel/wisdom/clock.h"
#include "petrel/wisdom/device_messages.h"
#include "petrel/wisdom/geometry.h"
#include "petrel/wisdom/world_info.h"

namespace petrel::atlas {

/// Noise model of the ball filter.
struct BallFilterParams {
  double accel_noise = 2.5;            ///< white acceleration stddev [m/s^2]
  double rolling_deceleration = 0.37;  ///< the floor slows a rolling ball [m/s^2]
  double range_sigma_base = 0.05;      ///< detection range stddev at 0 m [m]
  double range_sigma_per_m = 0.04;     ///< ... growing per metre
  double bearing_sigma = 0.03;         ///< [rad]
  double gate = 13.8;                  ///< chi-square gate (2 dof, 99.9 %)
  int outliers_to_reset = 3;           ///< consecutive gated detections restart the track
  double forget_after = 3.0;           ///< no detection for this long: confidence 0 [s]
  double max_speed = 12.0;             ///< velocity estimates are clamped to this [m/s]
};

/// Tracks one ball.
class BallFilter {
 public:
  explicit BallFilter(const BallFilterParams& params = {});

  /// Propagates the estimate to @p now (no-op before the first detection or
  /// for a time not after the last one).
  void Predict(wisdom::Time now);
  /// Adds a ball detection taken at @p stamp by a robot at @p pose with pose
  /// covariance @p pose_cov. Predicts to @p stamp first. Returns false if the
  /// detection was gated out (it then counts towards a track reset).
  bool Update(const wisdom::Detection& detection, const wisdom::Pose2D& pose,
              const Eigen::Matrix3d& pose_cov, wisdom::Time stamp);

  bool initialized() const { return initialized_; }
  /// State (x, y, vx, vy) in the field frame.
  const Eigen::Vector4d& state() const { return x_; }
  const Eigen::Matrix4d& covariance() const { return p_; }
  /// The estimate as the team sees it, at @p now: confidence falls with the
  /// time since the last detection; visible if that was within 0.2 s.
  wisdom::BallEstimate Estimate(wisdom::Time now) const;
  wisdom::Time last_update() const { return last_update_; }

 private:
  BallFilterParams params_;
  bool initialized_ = false;
  Eigen::Vector4d x_ = Eigen::Vector4d::Zero();
  Eigen::Matrix4d p_ = Eigen::Matrix4d::Identity();
  wisdom::Time time_{0};
  wisdom::Time last_update_{0};
  int outliers_ = 0;
};

}  // namespace petrel::atlas
