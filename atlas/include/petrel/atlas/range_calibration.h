#pragma once
/// @file
/// Range bias correction of camera detections, fitted against ground truth.

#include <vector>

#include "petrel/wisdom/device_messages.h"

namespace petrel::atlas {

/// A measured range and the true one, for fitting.
struct RangeSample {
  double measured = 0.0;  ///< [m]
  double truth = 0.0;     ///< [m]
};

/// corrected = scale * measured + offset, per detection kind.
struct LinearRangeCorrection {
  double scale = 1.0;
  double offset = 0.0;  ///< [m]
  double Apply(double measured) const { return scale * measured + offset; }
  /// Least-squares fit of @p samples. @throws std::invalid_argument with fewer
  /// than 2 samples or when every measured range is the same.
  static LinearRangeCorrection Fit(const std::vector<RangeSample>& samples);
};

/// The corrections vision applies to its ranges.
struct RangeCalibration {
  LinearRangeCorrection ball;
  LinearRangeCorrection obstacle;
  /// Corrects @p d's range by its kind (line points and posts are left as measured).
  wisdom::Detection Apply(const wisdom::Detection& d) const;
};

}  // namespace petrel::atlas
