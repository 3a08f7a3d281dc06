#include "parkstack/controller/safety.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace parkstack::controller {

double stop_within_speed_limit(double free_m, double decel_mps2, double latency_s) {
  if (free_m <= 0.0) return 0.0;
  // v latency + v^2 / (2 a) = free, solved for v >= 0.
  const double a_lat = decel_mps2 * latency_s;
  return -a_lat + std::sqrt(a_lat * a_lat + 2.0 * decel_mps2 * free_m);
}

Eigen::Vector2d in_car_frame(const core::Pose& pose, const Eigen::Vector2d& p) {
  const double c = std::cos(pose.heading), s = std::sin(pose.heading), dx = p.x() - pose.x, dy = p.y() - pose.y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

bool inside_footprint(const core::Pose& pose, const Eigen::Vector2d& p, const core::CarParams& car, double lateral_margin_m,
                      double longitudinal_margin_m) {
  const core::FootprintBox b = core::footprint_box(core::without_margin(car));
  const Eigen::Vector2d q = in_car_frame(pose, p);
  const double x = q.x(), y = q.y();
  return x >= b.x_min - longitudinal_margin_m && x <= b.x_max + longitudinal_margin_m && y >= b.y_min - lateral_margin_m &&
         y <= b.y_max + lateral_margin_m;
}

bool may_meet_driving_on(std::span<const PoseAhead> ahead, std::span<const Eigen::Vector2d> now_points,
                         const Eigen::Vector2d& velocity, double horizon_s, double speed_mps, double accel_mps2,
                         const core::CarParams& car, double margin_m) {
  constexpr double kStep_s = 0.25;
  if (ahead.empty()) return false;
  for (double t = 0.0; t <= horizon_s + 1e-9; t += kStep_s) {
    // Where the car can be by then, driving on at its speed or speeding up;
    // at the end of the path it stands.
    const double lo = std::min(speed_mps * t, ahead.back().s_m), hi = speed_mps * t + 0.5 * accel_mps2 * t * t;
    for (const PoseAhead& a : ahead) {
      if (a.s_m < lo - 0.05 && &a != &ahead.back()) continue;
      if (a.s_m > hi + 0.05 && a.s_m > lo + 0.05) break;
      for (const Eigen::Vector2d& p : now_points)
        if (inside_footprint(a.pose, p + t * velocity, car, margin_m, margin_m)) return true;
    }
  }
  return false;
}

bool walks_into_trailing_end(const core::Pose& pose, bool forward, std::span<const Eigen::Vector2d> now_points,
                             const Eigen::Vector2d& velocity, double horizon_s, const core::CarParams& car, double margin_m) {
  constexpr double kStep_s = 0.25;
  const core::FootprintBox b = core::footprint_box(core::without_margin(car));
  const double middle = 0.5 * (b.x_min + b.x_max);
  for (double t = 0.0; t <= horizon_s + 1e-9; t += kStep_s) {
    bool touches = false;
    for (const Eigen::Vector2d& p : now_points) {
      const Eigen::Vector2d at = p + t * velocity;
      if (!inside_footprint(pose, at, car, margin_m, margin_m)) continue;
      const double x = in_car_frame(pose, at).x();
      if (forward ? x >= middle : x <= middle) return false;  // it meets the end the car drives towards
      touches = true;
    }
    if (touches) return true;  // first on the end the car leaves behind
  }
  return false;
}

double free_distance(std::span<const PoseAhead> ahead, std::span<const Eigen::Vector2d> points,
                     const core::CarParams& car, double lateral_margin_m) {
  if (ahead.empty()) return std::numeric_limits<double>::infinity();
  // What overlaps the car where it stands (a moving object's predicted place)
  // is not ahead of it: stopping cannot keep it off, driving on takes the car
  // away. What is beside it within the margin counts once the path turns the
  // car into it.
  std::vector<Eigen::Vector2d> clear_of_car, beside_car;
  for (const Eigen::Vector2d& p : points) {
    if (inside_footprint(ahead.front().pose, p, car, 0.0)) continue;
    (inside_footprint(ahead.front().pose, p, car, lateral_margin_m) ? beside_car : clear_of_car).push_back(p);
  }
  for (const PoseAhead& a : ahead) {
    for (const Eigen::Vector2d& p : clear_of_car)
      if (inside_footprint(a.pose, p, car, lateral_margin_m)) return a.s_m;
    for (const Eigen::Vector2d& p : beside_car)
      if (inside_footprint(a.pose, p, car, 0.0)) return a.s_m;
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace parkstack::controller
