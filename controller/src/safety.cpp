#include "parkstack/controller/safety.hpp"

#include <cmath>
#include <limits>

namespace parkstack::controller {

double stop_within_speed_limit(double free_m, double decel_mps2, double latency_s) {
  if (free_m <= 0.0) return 0.0;
  // v latency + v^2 / (2 a) = free, solved for v >= 0.
  const double a_lat = decel_mps2 * latency_s;
  return -a_lat + std::sqrt(a_lat * a_lat + 2.0 * decel_mps2 * free_m);
}

double free_distance(std::span<const PoseAhead> ahead, std::span<const Eigen::Vector2d> points,
                     const core::CarParams& car, double lateral_margin_m) {
  const core::FootprintBox b = core::footprint_box(core::without_margin(car));
  for (const PoseAhead& a : ahead) {
    const double c = std::cos(a.pose.heading), s = std::sin(a.pose.heading);
    for (const Eigen::Vector2d& p : points) {
      // The point in the car's frame at that pose.
      const double dx = p.x() - a.pose.x, dy = p.y() - a.pose.y;
      const double x = c * dx + s * dy, y = -s * dx + c * dy;
      if (x >= b.x_min && x <= b.x_max && y >= b.y_min - lateral_margin_m && y <= b.y_max + lateral_margin_m)
        return a.s_m;
    }
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace parkstack::controller
