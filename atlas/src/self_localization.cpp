#include "petrel/atlas/self_localization.h"

#include <Eigen/Dense>
#include <cmath>

namespace petrel::atlas {

SelfLocalization::SelfLocalization(const wisdom::FieldGeometry& field,
                                   const LocalizationParams& params)
    : lines_(field), params_(params) {
  Reset({});
}

void SelfLocalization::Reset(const wisdom::Pose2D& pose, double sigma_xy, double sigma_theta) {
  pose_ = pose;
  covariance_ = Eigen::Vector3d(sigma_xy * sigma_xy, sigma_xy * sigma_xy, sigma_theta * sigma_theta)
                    .asDiagonal();
}

void SelfLocalization::Predict(const OdometryIncrement& inc) {
  const double c = std::cos(pose_.theta), s = std::sin(pose_.theta);
  Eigen::Matrix3d f = Eigen::Matrix3d::Identity();
  f(0, 2) = -s * inc.dx - c * inc.dy;
  f(1, 2) = c * inc.dx - s * inc.dy;
  pose_.x += c * inc.dx - s * inc.dy;
  pose_.y += s * inc.dx + c * inc.dy;
  pose_.theta = wisdom::WrapAngle(pose_.theta + inc.dtheta);
  const double dist = std::hypot(inc.dx, inc.dy);
  const double st = params_.odometry_noise_per_m * dist + 1e-4;
  const double sr = params_.odometry_noise_rad_per_rad * std::abs(inc.dtheta) +
                    params_.odometry_noise_rad_per_m * dist + 1e-4;
  const Eigen::Matrix3d q = Eigen::Vector3d(st * st, st * st, sr * sr).asDiagonal();
  covariance_ = f * covariance_ * f.transpose() + q;
}

int SelfLocalization::Correct(const std::vector<wisdom::Detection>& detections) {
  points_.clear();
  for (const wisdom::Detection& d : detections) {
    if (d.kind != wisdom::DetectionKind::kLinePoint || d.range_m > params_.max_range) continue;
    points_.emplace_back(d.range_m * std::cos(d.bearing_rad), d.range_m * std::sin(d.bearing_rad));
  }
  const int n = static_cast<int>(points_.size());
  if (n < params_.min_line_points) return 0;
  // Correlated points: together they carry at most reference_points' information.
  const double sigma =
      params_.line_point_sigma * std::sqrt(std::max(1.0, double(n) / params_.reference_points));
  const double inv_var = 1.0 / (sigma * sigma);
  const Eigen::Matrix3d prior_info = covariance_.inverse();
  const Eigen::Vector3d prior(pose_.x, pose_.y, pose_.theta);
  Eigen::Vector3d x = prior;
  Eigen::Matrix3d h = prior_info;
  double residual = 0.0;
  for (int it = 0; it < params_.iterations; ++it) {
    h = prior_info;
    Eigen::Vector3d dx = x - prior;
    dx[2] = wisdom::WrapAngle(dx[2]);
    Eigen::Vector3d g = prior_info * dx;
    const double c = std::cos(x[2]), s = std::sin(x[2]);
    residual = 0.0;
    for (const Eigen::Vector2d& p : points_) {
      const Eigen::Vector2d q(x[0] + c * p.x() - s * p.y(), x[1] + s * p.x() + c * p.y());
      Eigen::Vector2d grad;
      const double dist = lines_.Distance(q, &grad);
      residual += dist;
      const double w = 1.0 / (1.0 + (dist / params_.cauchy_scale) * (dist / params_.cauchy_scale));
      // d(q)/d(x, y, theta) = [I | dR/dtheta p]; chain with the distance gradient.
      const Eigen::Vector3d j(
          grad.x(), grad.y(),
          grad.x() * (-s * p.x() - c * p.y()) + grad.y() * (c * p.x() - s * p.y()));
      h += w * inv_var * j * j.transpose();
      g += w * inv_var * dist * j;
    }
    const Eigen::Vector3d step = -h.ldlt().solve(g);
    x += step;
    if (step.head<2>().norm() < 1e-4 && std::abs(step[2]) < 1e-4) break;
  }
  pose_ = {x[0], x[1], wisdom::WrapAngle(x[2])};
  covariance_ = h.inverse();
  covariance_ = 0.5 * (covariance_ + covariance_.transpose());
  last_residual_ = residual / n;
  return n;
}

wisdom::PoseCovariance SelfLocalization::covariance_array() const {
  wisdom::PoseCovariance out{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[static_cast<std::size_t>(3 * r + c)] = covariance_(r, c);
  }
  return out;
}

}  // namespace petrel::atlas
