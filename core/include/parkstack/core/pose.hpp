#pragma once
// A planar pose of the rear-axle midpoint, and angle helpers.
#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace parkstack::core {

struct Pose {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;  // rad, counter-clockwise from +x

  Eigen::Vector2d position() const { return {x, y}; }
  bool operator==(const Pose&) const = default;
};

/// Normalises an angle to (-pi, pi].
inline double normalize_angle(double a) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  // fmod(a, 2 pi), without the call below 4 pi, where one subtraction is exact (Sterbenz) and equal to it.
  if (std::abs(a) >= two_pi) a = std::abs(a) < 2.0 * two_pi ? a - std::copysign(two_pi, a) : std::fmod(a, two_pi);
  if (a <= -std::numbers::pi) a += two_pi;
  if (a > std::numbers::pi) a -= two_pi;
  return a;
}

/// Absolute heading difference in [0, pi].
inline double heading_difference(double a, double b) { return std::abs(normalize_angle(a - b)); }

// sqrt rather than hypot: planar distances here never come near overflow, and hypot is several times slower.
inline double distance(const Pose& a, const Pose& b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return std::sqrt(dx * dx + dy * dy);
}

}  // namespace parkstack::core
