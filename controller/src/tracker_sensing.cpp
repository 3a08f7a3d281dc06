// The tracker's senses (tracker.hpp): perception of the echoes, the safety
// layer's speed limit (safety.hpp), and what it saw standing in the way, for a
// replan around it.
#include <algorithm>
#include <cmath>
#include <limits>

#include "parkstack/controller/tracker.hpp"
#include "parkstack/core/geometry.hpp"

namespace parkstack::controller {

void Tracker::enable_sensing(std::vector<core::RangeSensor> sensors, MapRayQuery map, const PerceptionParams& params) {
  perception_.emplace(std::move(sensors), params, std::move(map));
}

void Tracker::perceive(double t_s, std::span<const core::RangeReturn> echoes) {
  now_s_ = t_s;
  if (!perception_) return;
  // Each firing is placed with the estimate of the step it went out at.
  for (std::size_t i = 0; i < echoes.size();) {
    std::size_t j = i;
    while (j < echoes.size() && echoes[j].measured_at_s == echoes[i].measured_at_s) ++j;
    const double then = echoes[i].measured_at_s;
    core::Pose pose = estimate_;
    for (const auto& [t, p] : estimates_)
      if (t <= then + 1e-9) pose = p;
    perception_->observe(echoes.subspan(i, j - i), pose, then);
    i = j;
  }
  perception_->expire(t_s);
}

core::Obstacles Tracker::seen_obstacles() const {
  // A small circle on every point: an object's outline as far as the sensors
  // saw it, never a disc over the car beside it; wide enough that a path around
  // it leaves the safety layer's margin free, and shrunk to leave the car where
  // it stands free (the replan starts there).
  constexpr double kGap_m = 0.02;
  const double radius = params_.safety.lateral_margin_m + 0.15;
  core::Obstacles out;
  if (!perception_) return out;
  const core::FootprintBox b = core::footprint_box(core::without_margin(scenario_.car));
  const double c = std::cos(estimate_.heading), s = std::sin(estimate_.heading);
  auto add = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = p - estimate_.position();
    const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
    const double to_car = core::point_box_distance(local, {b.x_min, b.y_min}, {b.x_max, b.y_max});
    const double r = std::min(radius, to_car - scenario_.car.safety_margin - kGap_m);
    if (r > 0.0) out.circles.push_back({p, r});
  };
  for (const auto& [cell, p] : standing_) add(p);
  for (const auto& p : perception_->remembered()) add(p);
  for (const auto& t : perception_->objects())
    for (const auto& p : t.points) add(p.position);
  return out;
}

void Tracker::remember_standing() {
  // What stands in the way while the car waits, seen from where it waits: kept
  // for the rest of the run (a replan plans around all of it), one point a cell.
  for (const auto& t : perception_->objects())
    if (!perception_->moving(t))
      for (const auto& p : t.points) standing_.try_emplace(Perception::cell_of(p.position), p.position);
}

double Tracker::safety_cap(const VehicleState& ahead) {
  constexpr double kStep_m = 0.1, kMaxPrediction_s = 3.0, kBlockedSlack_m = 0.3;
  const SafetyParams& sp = params_.safety;
  if (!perception_ || !sp.enabled) return std::numeric_limits<double>::infinity();
  // Moving objects are met where they will be while the car stops, if the
  // car driving on could meet them, unless they come at the car's back end
  // (safety.hpp).
  const double stopping_s = params_.sensing_latency_s + std::abs(ahead.speed_mps) / params_.controller.max_decel_mps2;
  const double predict_s = std::min(stopping_s, kMaxPrediction_s);
  const auto poses = pursuit_->poses_along(ahead.pose, kStep_m, sp.horizon_m);
  const bool forward = poses.size() < 2 || in_car_frame(poses[0].pose, poses[1].pose.position()).x() >= 0.0;
  std::vector<Eigen::Vector2d> points = perception_->remembered();
  for (const auto& t : perception_->objects()) {
    auto more = perception_->track_points(t, now_s_, 0.0);
    if (perception_->moving(t) &&
        may_meet_driving_on(poses, more, t.velocity, kMaxPrediction_s, std::abs(ahead.speed_mps),
                            params_.controller.max_accel_mps2, scenario_.car, sp.lateral_margin_m) &&
        !walks_into_trailing_end(ahead.pose, forward, more, t.velocity, kMaxPrediction_s, scenario_.car, sp.lateral_margin_m))
      more = perception_->track_points(t, now_s_, predict_s);
    points.insert(points.end(), more.begin(), more.end());
  }
  const double free = points.empty() ? std::numeric_limits<double>::infinity()
                                     : free_distance(poses, points, scenario_.car, sp.lateral_margin_m);
  const double cap = stop_within_speed_limit(free - sp.standoff_m, params_.controller.max_decel_mps2, params_.sensing_latency_s);
  while (!caps_.empty() && caps_.back().second >= cap) caps_.pop_back();  // the least over the window, kept in order
  caps_.emplace_back(now_s_, cap);
  while (now_s_ - caps_.front().first > sp.release_s) caps_.pop_front();
  // Blocked: something within reach of the standoff. The car may creep up to
  // it, but it counts as held, and only a way clear for release_s frees it.
  if (free - sp.standoff_m < kBlockedSlack_m) last_blocked_s_ = now_s_;
  return caps_.front().second;
}

}  // namespace parkstack::controller
