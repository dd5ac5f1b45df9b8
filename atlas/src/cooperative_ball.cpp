#include "petrel/atlas/cooperative_ball.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace petrel::atlas {
namespace {

struct Candidate {
  wisdom::Vec2 position;
  wisdom::Vec2 velocity;
  double variance = 0.0;
  double confidence = 0.0;
  double age = 0.0;
};

}  // namespace

std::vector<BallReport> CooperativeBall::ReportsOf(const std::vector<wisdom::WorldInfo>& infos) {
  std::vector<BallReport> out;
  for (const wisdom::WorldInfo& w : infos) {
    if (w.ball.confidence <= 0.0) continue;
    const double var_xy = std::max(0.0, 0.5 * (w.pose_covariance[0] + w.pose_covariance[4]));
    out.push_back({w.robot, w.ball, w.stamp, std::sqrt(var_xy)});
  }
  return out;
}

wisdom::BallEstimate CooperativeBall::Fuse(const wisdom::BallEstimate& own, double own_pose_sigma,
                                           const std::vector<BallReport>& teammates,
                                           wisdom::Time now) const {
  std::vector<Candidate> c;
  auto add = [&](const wisdom::BallEstimate& b, wisdom::Time stamp, double pose_sigma) {
    if (b.confidence <= 0.0) return;
    // Stamps come from the bus: one too far from now for 64 bits of
    // nanoseconds is from no sensible time (and must not overflow).
    std::int64_t since_ns = 0;
    if (__builtin_sub_overflow(now.count(), stamp.count(), &since_ns)) return;
    const double extra = std::max(0.0, wisdom::ToSeconds(wisdom::Duration(since_ns)));
    const double age = wisdom::ToSeconds(b.age) + extra;
    if (age > params_.max_age) return;
    Candidate k;
    k.position = b.position + extra * b.velocity;
    k.velocity = b.velocity;
    const double sigma = params_.base_sigma / std::max(0.05, b.confidence) +
                         params_.sigma_per_second * age + pose_sigma;
    k.variance = sigma * sigma;
    k.confidence = b.confidence;
    k.age = age;
    c.push_back(k);
  };
  add(own, now, own_pose_sigma);
  for (const BallReport& r : teammates) add(r.ball, r.stamp, r.pose_sigma);

  wisdom::BallEstimate out;
  out.visible = own.visible;
  if (c.empty()) return out;
  const Candidate& best = *std::min_element(
      c.begin(), c.end(),
      [](const Candidate& a, const Candidate& b) { return a.variance < b.variance; });
  double wsum = 0.0, conf = 0.0, age = 1e9;
  wisdom::Vec2 p, v;
  for (const Candidate& k : c) {
    const double gate = params_.consistency_sigmas * std::sqrt(k.variance + best.variance);
    if (wisdom::Distance(k.position, best.position) > gate) continue;
    const double w = 1.0 / k.variance;
    wsum += w;
    p = p + w * k.position;
    v = v + w * k.velocity;
    conf = std::max(conf, k.confidence);
    age = std::min(age, k.age);
  }
  out.position = (1.0 / wsum) * p;
  out.velocity = (1.0 / wsum) * v;
  out.confidence = std::clamp(conf * (1.0 - age / params_.max_age), 0.0, 1.0);
  out.age = wisdom::Seconds(age);
  return out;
}

}  // namespace petrel::atlas
