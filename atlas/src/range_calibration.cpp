#include "petrel/atlas/range_calibration.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace petrel::atlas {

LinearRangeCorrection LinearRangeCorrection::Fit(const std::vector<RangeSample>& samples) {
  if (samples.size() < 2) {
    throw std::invalid_argument("LinearRangeCorrection::Fit: need at least 2 samples, got " +
                                std::to_string(samples.size()));
  }
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const RangeSample& s : samples) {
    sx += s.measured;
    sy += s.truth;
    sxx += s.measured * s.measured;
    sxy += s.measured * s.truth;
  }
  const double n = static_cast<double>(samples.size());
  const double den = n * sxx - sx * sx;
  if (std::abs(den) < 1e-12 * std::max(1.0, n * sxx)) {
    throw std::invalid_argument("LinearRangeCorrection::Fit: every measured range is the same");
  }
  LinearRangeCorrection c;
  c.scale = (n * sxy - sx * sy) / den;
  c.offset = (sy - c.scale * sx) / n;
  return c;
}

wisdom::Detection RangeCalibration::Apply(const wisdom::Detection& d) const {
  wisdom::Detection out = d;
  switch (d.kind) {
    case wisdom::DetectionKind::kBall: out.range_m = std::max(0.0, ball.Apply(d.range_m)); break;
    case wisdom::DetectionKind::kObstacle:
      out.range_m = std::max(0.0, obstacle.Apply(d.range_m));
      break;
    case wisdom::DetectionKind::kGoalPost:
    case wisdom::DetectionKind::kLinePoint: break;
  }
  return out;
}

}  // namespace petrel::atlas
