#pragma once
// What the robot benches share: where the programs they start are, the steady
// clock they time with, and how they summarise samples.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "petrel/testing/subprocess.h"

namespace petrel::bench {

using Clock = std::chrono::steady_clock;

inline double Ms(Clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}
inline double Seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

/// The @p q quantile of @p v, linearly interpolated between ranks; 0 when empty.
inline double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double k = q * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(k));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (k - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

/// The program @p name in @p dir, or in this build's bin/ when @p dir is empty.
inline std::string Bin(const std::string& dir, const std::string& name) {
  return dir.empty() ? testing::BinPath(name) : dir + "/" + name;
}

}  // namespace petrel::bench
