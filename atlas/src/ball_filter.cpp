#include "petrel/atlas/ball_filter.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace petrel::atlas {

BallFilter::BallFilter(const BallFilterParams& params) : params_(params) {}

void BallFilter::Predict(wisdom::Time now) {
  if (!initialized_ || now <= time_) return;
  const double dt = wisdom::ToSeconds(now - time_);
  time_ = now;
  Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
  f(0, 2) = f(1, 3) = dt;
  x_ = f * x_;
  // Rolling friction: the speed drops by a constant deceleration until the ball stops.
  const double speed = x_.tail<2>().norm();
  if (speed > 1e-9)
    x_.tail<2>() *= std::max(0.0, speed - params_.rolling_deceleration * dt) / speed;
  const double q = params_.accel_noise * params_.accel_noise;
  Eigen::Matrix4d qm = Eigen::Matrix4d::Zero();
  const double dt2 = dt * dt, dt3 = dt2 * dt / 2, dt4 = dt2 * dt2 / 4;
  qm(0, 0) = qm(1, 1) = dt4 * q;
  qm(0, 2) = qm(2, 0) = qm(1, 3) = qm(3, 1) = dt3 * q;
  qm(2, 2) = qm(3, 3) = dt2 * q;
  p_ = f * p_ * f.transpose() + qm;
}

bool BallFilter::Update(const wisdom::Detection& d, const wisdom::Pose2D& pose,
                        const Eigen::Matrix3d& pose_cov, wisdom::Time stamp) {
  const double a = pose.theta + d.bearing_rad;
  const double ca = std::cos(a), sa = std::sin(a);
  const Eigen::Vector2d z(pose.x + d.range_m * ca, pose.y + d.range_m * sa);
  // Measurement covariance: range along the ray, bearing (and heading) across
  // it, plus the robot's position uncertainty.
  const double sr = params_.range_sigma_base + params_.range_sigma_per_m * d.range_m;
  const double sb = params_.bearing_sigma;
  const Eigen::Vector2d along(ca, sa), across(-sa, ca);
  const Eigen::Matrix2d r =
      sr * sr * along * along.transpose() +
      d.range_m * d.range_m * (sb * sb + pose_cov(2, 2)) * across * across.transpose() +
      pose_cov.topLeftCorner<2, 2>();
  if (!initialized_) {
    x_ << z, 0.0, 0.0;
    p_.setZero();
    p_.topLeftCorner<2, 2>() = r;
    p_(2, 2) = p_(3, 3) = 4.0;  // (2 m/s)^2: unknown velocity
    initialized_ = true;
    time_ = last_update_ = stamp;
    outliers_ = 0;
    return true;
  }
  Predict(stamp);
  const Eigen::Vector2d innovation = z - x_.head<2>();
  const Eigen::Matrix2d s = p_.topLeftCorner<2, 2>() + r;
  const double mahalanobis = innovation.dot(s.ldlt().solve(innovation));
  if (mahalanobis > params_.gate) {
    if (++outliers_ >= params_.outliers_to_reset) {
      initialized_ = false;  // the ball moved unexpectedly (kicked): restart here
      return Update(d, pose, pose_cov, stamp);
    }
    return false;
  }
  outliers_ = 0;
  const Eigen::Matrix<double, 4, 2> k = p_.leftCols<2>() * s.inverse();
  x_ += k * innovation;
  p_ = (Eigen::Matrix4d::Identity() - k * Eigen::Matrix<double, 2, 4>::Identity()) * p_;
  p_ = 0.5 * (p_ + p_.transpose());
  const double speed = x_.tail<2>().norm();
  if (speed > params_.max_speed) x_.tail<2>() *= params_.max_speed / speed;
  last_update_ = stamp;
  return true;
}

wisdom::BallEstimate BallFilter::Estimate(wisdom::Time now) const {
  wisdom::BallEstimate e;
  if (!initialized_) return e;
  const double age = std::max(0.0, wisdom::ToSeconds(now - last_update_));
  const double dt = std::max(0.0, wisdom::ToSeconds(now - time_));
  Eigen::Vector2d v = x_.tail<2>();
  const double speed = v.norm();
  const double travel_time =
      speed > 1e-9 ? std::min(dt, speed / params_.rolling_deceleration) : 0.0;
  const Eigen::Vector2d pos = x_.head<2>() + v * travel_time -
                              (speed > 1e-9 ? Eigen::Vector2d(0.5 * params_.rolling_deceleration *
                                                              travel_time * travel_time * v / speed)
                                            : Eigen::Vector2d::Zero());
  if (speed > 1e-9) v *= std::max(0.0, speed - params_.rolling_deceleration * dt) / speed;
  e.visible = age < 0.2;
  e.position = {pos.x(), pos.y()};
  e.velocity = {v.x(), v.y()};
  const double spread = std::sqrt(std::max(0.0, p_.topLeftCorner<2, 2>().trace()));
  e.confidence = std::clamp((1.0 - age / params_.forget_after) / (1.0 + spread), 0.0, 1.0);
  e.age = wisdom::Seconds(age);
  return e;
}

}  // namespace petrel::atlas
