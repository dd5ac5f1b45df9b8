#include "petrel/atlas/odometry.h"

#include <cmath>

namespace petrel::atlas {

Odometry::Odometry(const OdometryParams& params) : params_(params), kinematics_(params.base) {}

void Odometry::Update(const std::vector<GyroSample>& gyro,
                      const std::vector<EncoderSample>& encoders,
                      std::vector<OdometryIncrement>* out) {
  std::size_t g = 0;
  for (const EncoderSample& e : encoders) {
    while (g < gyro.size() && gyro[g].stamp <= e.stamp) AddGyro(gyro[g++]);
    if (auto inc = AddEncoders(e)) out->push_back(*inc);
  }
  while (g < gyro.size()) AddGyro(gyro[g++]);
}

void Odometry::AddGyro(const GyroSample& g) {
  if (last_gyro_stamp_ && g.stamp > *last_gyro_stamp_) {
    const double dt = wisdom::ToSeconds(g.stamp - *last_gyro_stamp_);
    gyro_raw_ += g.rate_rad_s * dt;
    gyro_heading_ += (g.rate_rad_s - gyro_bias_) * dt;
    gyro_time_ += dt;
  }
  last_gyro_stamp_ = g.stamp;
}

std::optional<OdometryIncrement> Odometry::AddEncoders(const EncoderSample& e) {
  // A sample stamped like the last one adds no interval; the counters are
  // cumulative, so its motion is counted by the next one (nothing is lost).
  if (last_encoders_ && e.stamp == last_encoders_->stamp) return std::nullopt;
  if (!last_encoders_ || e.stamp < last_encoders_->stamp) {
    last_encoders_ = e;
    gyro_heading_ = gyro_raw_ = gyro_time_ = 0.0;
    return std::nullopt;
  }
  OdometryIncrement inc;
  inc.stamp = e.stamp;
  inc.dt = wisdom::ToSeconds(e.stamp - last_encoders_->stamp);
  Eigen::Vector3d wheel_angle;
  for (int i = 0; i < 3; ++i) {
    const auto d =
        e.ticks[static_cast<std::size_t>(i)] - last_encoders_->ticks[static_cast<std::size_t>(i)];
    wheel_angle[i] = static_cast<double>(d) / params_.ticks_per_wheel_rad;
  }
  // Rotation of the wheels over the interval maps linearly to body displacement.
  const BodyTwist disp = kinematics_.TwistFromWheels(wheel_angle);
  double dtheta = disp.wz;
  const bool have_gyro = gyro_time_ > 0.5 * inc.dt;
  if (have_gyro)
    dtheta = params_.gyro_weight * gyro_heading_ + (1.0 - params_.gyro_weight) * disp.wz;
  // At a standstill (no tick moved) the gyro shows only its bias.
  const bool still = wheel_angle.cwiseAbs().maxCoeff() * params_.ticks_per_wheel_rad < 0.5;
  if (params_.estimate_gyro_bias && have_gyro && still) {
    const double rate = gyro_raw_ / gyro_time_;
    bias_samples_ = std::min(bias_samples_ + 1, 500);
    gyro_bias_ += (rate - gyro_bias_) / bias_samples_;
    dtheta = 0.0;
  }
  // Straight-line displacement along the interval's mean heading.
  const double mid = 0.5 * dtheta;
  inc.dx = std::cos(mid) * disp.vx - std::sin(mid) * disp.vy;
  inc.dy = std::sin(mid) * disp.vx + std::cos(mid) * disp.vy;
  inc.dtheta = dtheta;
  const double c = std::cos(pose_.theta), s = std::sin(pose_.theta);
  pose_.x += c * inc.dx - s * inc.dy;
  pose_.y += s * inc.dx + c * inc.dy;
  pose_.theta = wisdom::WrapAngle(pose_.theta + inc.dtheta);
  twist_ = {disp.vx / inc.dt, disp.vy / inc.dt, dtheta / inc.dt};
  last_encoders_ = e;
  gyro_heading_ = gyro_raw_ = gyro_time_ = 0.0;
  return inc;
}

}  // namespace petrel::atlas
