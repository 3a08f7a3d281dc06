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

namespace {
// The car's body at a pose, its heading's cosine and sine worked out once for
// all the points asked about it (the safety layer asks every control step).
struct BodyAt {
  BodyAt(const core::Pose& at, const core::FootprintBox& box)
      : pose(at), c(std::cos(at.heading)), s(std::sin(at.heading)), b(box) {}
  Eigen::Vector2d local(const Eigen::Vector2d& p) const {
    const double dx = p.x() - pose.x, dy = p.y() - pose.y;
    return {c * dx + s * dy, -s * dx + c * dy};
  }
  bool holds(const Eigen::Vector2d& p, double lateral_margin_m, double longitudinal_margin_m = 0.0) const {
    const Eigen::Vector2d q = local(p);
    return q.x() >= b.x_min - longitudinal_margin_m && q.x() <= b.x_max + longitudinal_margin_m &&
           q.y() >= b.y_min - lateral_margin_m && q.y() <= b.y_max + lateral_margin_m;
  }
  core::Pose pose;
  double c, s;
  core::FootprintBox b;
};

std::vector<BodyAt> bodies_along(std::span<const PoseAhead> ahead, const core::CarParams& car) {
  const core::FootprintBox box = core::footprint_box(core::without_margin(car));
  std::vector<BodyAt> out;
  out.reserve(ahead.size());
  for (const PoseAhead& a : ahead) out.emplace_back(a.pose, box);
  return out;
}
}  // namespace

Eigen::Vector2d in_car_frame(const core::Pose& pose, const Eigen::Vector2d& p) { return BodyAt(pose, {}).local(p); }

bool inside_footprint(const core::Pose& pose, const Eigen::Vector2d& p, const core::CarParams& car, double lateral_margin_m,
                      double longitudinal_margin_m) {
  return BodyAt(pose, core::footprint_box(core::without_margin(car))).holds(p, lateral_margin_m, longitudinal_margin_m);
}

bool may_meet_driving_on(std::span<const PoseAhead> ahead, std::span<const Eigen::Vector2d> now_points,
                         const Eigen::Vector2d& velocity, double horizon_s, double speed_mps, double accel_mps2,
                         const core::CarParams& car, double margin_m) {
  constexpr double kStep_s = 0.25;
  if (ahead.empty()) return false;
  const std::vector<BodyAt> bodies = bodies_along(ahead, car);
  for (double t = 0.0; t <= horizon_s + 1e-9; t += kStep_s) {
    // Where the car can be by then, driving on at its speed or speeding up;
    // at the end of the path it stands.
    const double lo = std::min(speed_mps * t, ahead.back().s_m), hi = speed_mps * t + 0.5 * accel_mps2 * t * t;
    for (std::size_t i = 0; i < ahead.size(); ++i) {
      const double at_m = ahead[i].s_m;
      if (at_m < lo - 0.05 && i + 1 != ahead.size()) continue;
      if (at_m > hi + 0.05 && at_m > lo + 0.05) break;
      for (const Eigen::Vector2d& p : now_points)
        if (bodies[i].holds(p + t * velocity, margin_m, margin_m)) return true;
    }
  }
  return false;
}

bool walks_into_trailing_end(const core::Pose& pose, bool forward, std::span<const Eigen::Vector2d> now_points,
                             const Eigen::Vector2d& velocity, double horizon_s, const core::CarParams& car, double margin_m) {
  constexpr double kStep_s = 0.25;
  const BodyAt body(pose, core::footprint_box(core::without_margin(car)));
  const double middle = 0.5 * (body.b.x_min + body.b.x_max);
  for (double t = 0.0; t <= horizon_s + 1e-9; t += kStep_s) {
    bool touches = false;
    for (const Eigen::Vector2d& p : now_points) {
      const Eigen::Vector2d at = p + t * velocity;
      if (!body.holds(at, margin_m, margin_m)) continue;
      const double x = body.local(at).x();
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
  const std::vector<BodyAt> bodies = bodies_along(ahead, car);
  // What overlaps the car where it stands (a moving object's predicted place)
  // is not ahead of it: stopping cannot keep it off, driving on takes the car
  // away. What is beside it within the margin counts once the path turns the
  // car into it.
  std::vector<Eigen::Vector2d> clear_of_car, beside_car;
  for (const Eigen::Vector2d& p : points) {
    if (bodies.front().holds(p, 0.0)) continue;
    (bodies.front().holds(p, lateral_margin_m) ? beside_car : clear_of_car).push_back(p);
  }
  for (std::size_t i = 0; i < ahead.size(); ++i) {
    for (const Eigen::Vector2d& p : clear_of_car)
      if (bodies[i].holds(p, lateral_margin_m)) return ahead[i].s_m;
    for (const Eigen::Vector2d& p : beside_car)
      if (bodies[i].holds(p, 0.0)) return ahead[i].s_m;
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace parkstack::controller
