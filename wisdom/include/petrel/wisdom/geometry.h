#pragma once
/// @file
/// Plain 2-D geometry of the field: positions in metres, angles in radians, in
/// the field frame (origin at the centre spot, x towards the opponent goal, y to
/// the left, theta counter-clockwise from x).

#include <array>
#include <cmath>

namespace petrel::wisdom {

/// A 2-D vector [m] or [m/s].
struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  friend bool operator==(const Vec2& a, const Vec2& b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(const Vec2& a, const Vec2& b) { return !(a == b); }
  friend Vec2 operator+(const Vec2& a, const Vec2& b) { return {a.x + b.x, a.y + b.y}; }
  friend Vec2 operator-(const Vec2& a, const Vec2& b) { return {a.x - b.x, a.y - b.y}; }
  friend Vec2 operator*(double k, const Vec2& a) { return {k * a.x, k * a.y}; }
  /// Length. sqrt, not std::hypot: field-sized values cannot overflow, and
  /// hypot's care costs ten times as much in the navigator's inner loops.
  double norm() const { return std::sqrt(x * x + y * y); }
  double squared_norm() const { return x * x + y * y; }
};

/// Distance between two points [m].
inline double Distance(const Vec2& a, const Vec2& b) {
  return (a - b).norm();
}

/// Dot product.
inline double Dot(const Vec2& a, const Vec2& b) {
  return a.x * b.x + a.y * b.y;
}

/// Direction of @p v [rad] in (-pi, pi]; 0 for the zero vector.
inline double Heading(const Vec2& v) {
  return std::atan2(v.y, v.x);
}

/// The unit vector of heading @p theta [rad].
inline Vec2 UnitVector(double theta) {
  return {std::cos(theta), std::sin(theta)};
}

/// @p v scaled to length 1, or @p fallback when @p v is shorter than 1e-9 m (a
/// direction between two coincident points is undefined; the caller chooses one).
inline Vec2 Normalized(const Vec2& v, const Vec2& fallback) {
  const double n = v.norm();
  return n < 1e-9 ? fallback : Vec2{v.x / n, v.y / n};
}

/// Distance from @p p to the segment from @p a to @p b [m].
inline double DistanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = Dot(ab, ab);
  if (len2 < 1e-18) return Distance(p, a);
  double t = Dot(p - a, ab) / len2;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return Distance(p, a + t * ab);
}

/// A posture on the field: position [m] and heading theta [rad] in (-pi, pi].
struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Vec2 position() const { return {x, y}; }
  friend bool operator==(const Pose2D& a, const Pose2D& b) {
    return a.x == b.x && a.y == b.y && a.theta == b.theta;
  }
  friend bool operator!=(const Pose2D& a, const Pose2D& b) { return !(a == b); }
};

/// Covariance of (x, y, theta), row-major 3 x 3 [m^2, m^2, rad^2 and cross terms].
using PoseCovariance = std::array<double, 9>;

/// Wraps an angle to (-pi, pi].
inline double WrapAngle(double a) {
  constexpr double kPi = 3.14159265358979323846;
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

/// The absolute difference between two headings [rad], in [0, pi].
inline double AngleBetween(double a, double b) {
  return std::fabs(WrapAngle(a - b));
}

/// Degrees to radians.
constexpr double Degrees(double deg) {
  return deg * 3.14159265358979323846 / 180.0;
}

}  // namespace petrel::wisdom
