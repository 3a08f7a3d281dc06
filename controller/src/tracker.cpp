#include "parkstack/controller/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "parkstack/core/geometry.hpp"

namespace parkstack::controller {

namespace {
constexpr double kClearanceSlack_m = 0.005;  // a path from near an obstacle may come this much nearer

std::size_t delay_steps(const TrackerParams& p) {
  return static_cast<std::size_t>(std::lround(p.controller.actuation_delay_s / p.dt_s));
}

// Without compensation the controller takes the actuators to be ideal.
TrackerParams with_calibration(TrackerParams p) {
  if (!p.controller.delay_compensation) p.controller.actuation_delay_s = p.controller.speed_lag_s = 0.0;
  return p;
}
}  // namespace

Tracker::Tracker(const core::Path& path, const core::Scenario& scenario, const TrackerParams& params,
                 ClearanceQuery clearance)
    : scenario_(scenario), params_(with_calibration(params)), clearance_(std::move(clearance)),
      pursuit_(std::make_unique<PurePursuit>(path, scenario.car, params_.controller, /*steer_first=*/true, clearance_)),
      compensator_(delay_steps(params_), params.dt_s, scenario.car, params_.controller.max_steer_rate_radps,
                   params_.controller.speed_lag_s),
      clearance_bound_(params.replan.min_clearance_m) {}

void Tracker::estimate_pose(const Measurement& m) {
  if (!params_.controller.pose_filter) {
    estimate_ = m.pose;
    return;
  }
  if (!filter_) {
    filter_.emplace(m.pose, params_.filter);
  } else {
    // Odometry over the step just driven: the mean of its two ends.
    filter_->predict(0.5 * (previous_->speed_mps + m.speed_mps), 0.5 * (previous_->steer_rad + m.steer_rad),
                     scenario_.car.wheelbase, params_.dt_s);
    filter_->correct(m.pose);
  }
  estimate_ = filter_->estimate();
}

double Tracker::clearance_ahead(const VehicleState& ahead) const {
  // Where the car stands if it brakes now: braking only starts once the
  // command has crossed the delay (`ahead`), and then takes its stopping distance.
  // The brake keeps steering along the path (brake()), so the car stops on it,
  // with the offset it has now: not on the arc its wheels hold, which leaves a
  // change of curvature steered while rolling (speed_profile.hpp) at a tangent.
  const double v = ahead.speed_mps;
  const double braking_m = stopping_distance(v, params_.controller.max_decel_mps2, params_.controller.speed_lag_s);
  const core::Pose stop = pursuit_->pose_along(ahead.pose, braking_m);
  // Each query is a Box2D probe in the sim step: without a delay `ahead` is the estimate, asked once.
  const double here = clearance_(estimate_);
  const double after_delay = ahead.pose == estimate_ ? here : clearance_(ahead.pose);
  return std::min({here, after_delay, clearance_(stop)});
}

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
  for (const auto& t : perception_->objects())
    for (const auto& p : t.points) add(p.position);
  return out;
}

void Tracker::remember_standing() {
  // What stands in the way while the car waits, seen from where it waits: kept
  // for the rest of the run (a replan plans around all of it), one point a cell.
  constexpr double kCell_m = 0.1;
  for (const auto& t : perception_->objects())
    if (t.velocity.norm() < PerceptionParams{}.moving_speed_mps)
      for (const auto& p : t.points)
        standing_.try_emplace({std::lround(std::floor(p.position.x() / kCell_m)), std::lround(std::floor(p.position.y() / kCell_m))},
                              p.position);
}

double Tracker::safety_cap(const VehicleState& ahead) {
  constexpr double kStep_m = 0.1, kMaxPrediction_s = 3.0, kBlockedSlack_m = 0.3;
  const SafetyParams& sp = params_.safety;
  if (!perception_ || !sp.enabled) return std::numeric_limits<double>::infinity();
  // Moving objects are met where they will be while the car stops.
  const double stopping_s = params_.sensing_latency_s + std::abs(ahead.speed_mps) / params_.controller.max_decel_mps2;
  const auto points = perception_->points_now(now_s_, std::min(stopping_s, kMaxPrediction_s));
  const double free = points.empty() ? std::numeric_limits<double>::infinity()
                                     : free_distance(pursuit_->poses_along(ahead.pose, kStep_m, sp.horizon_m), points,
                                                     scenario_.car, sp.lateral_margin_m);
  const double cap = stop_within_speed_limit(free - sp.standoff_m, params_.controller.max_decel_mps2, params_.sensing_latency_s);
  while (!caps_.empty() && caps_.back().second >= cap) caps_.pop_back();  // the least over the window, kept in order
  caps_.emplace_back(now_s_, cap);
  while (now_s_ - caps_.front().first > sp.release_s) caps_.pop_front();
  // Blocked: something within reach of the standoff. The car may creep up to
  // it, but it counts as held, and only a way clear for release_s frees it.
  if (free - sp.standoff_m < kBlockedSlack_m) last_blocked_s_ = now_s_;
  return caps_.front().second;
}

bool Tracker::may_replan() const {
  return params_.replan.enabled && attempts_ < static_cast<int>(params_.replan.max_replans);
}

void Tracker::trigger(std::string reason) {
  mode_ = Mode::braking;
  pending_reason_ = std::move(reason);
}

Command Tracker::brake(const VehicleState& ahead, const Measurement& m) {
  // Stop on the spot (as hard as the car may), steering along the path while
  // it rolls (wheels held once it stands); then ask.
  Command cmd = last_;
  cmd.finished = false;
  cmd.stopped_at.reset();
  if (std::abs(ahead.speed_mps) >= params_.controller.stop_speed_mps) {
    if (const auto steer = pursuit_->steer_along(ahead.pose, ahead.speed_mps)) cmd.steer_rad = *steer;
  }
  const double slower = std::max(0.0, std::abs(last_.speed_mps) - params_.controller.max_decel_mps2 * params_.dt_s);
  cmd.speed_mps = std::copysign(slower, last_.speed_mps);
  const double stop = params_.controller.stop_speed_mps;
  if (mode_ == Mode::braking && std::abs(m.speed_mps) < stop && std::abs(ahead.speed_mps) < stop && slower == 0.0) {
    mode_ = Mode::waiting;
    request_ = pending_reason_;
  }
  return cmd;
}

Command Tracker::update(const Measurement& m) {
  estimate_pose(m);
  previous_ = m;
  const VehicleState ahead = compensator_.predict({estimate_, m.speed_mps, m.steer_rad});
  Command cmd;
  if (mode_ != Mode::tracking) {
    cmd = brake(ahead, m);
  } else {
    const double cap = safety_cap(ahead);
    const bool was_held = held_;
    held_ = perception_ && now_s_ - last_blocked_s_ <= params_.safety.release_s;
    if (held_ && !was_held) held_since_s_ = now_s_;
    cmd = pursuit_->update(ahead.pose, ahead.speed_mps, ahead.steer_rad, params_.dt_s, cap);
    const double stop = params_.controller.stop_speed_mps;
    if (held_ && std::abs(m.speed_mps) < stop) remember_standing();
    if (held_ && now_s_ - held_since_s_ >= params_.safety.replan_after_s && std::abs(m.speed_mps) < stop &&
        may_replan()) {
      char why[160];
      std::snprintf(why, sizeof why, "blocked for %.1f s by something standing in the way", now_s_ - held_since_s_);
      trigger(why);
      cmd = brake(ahead, m);
    }
    if (cmd.stopped_at && may_replan()) {
      // Stopped at a cusp or the end: where it will stand once the commands in flight have acted.
      const auto reason = cmd.finished ? missed_goal(ahead.pose, scenario_.goal, scenario_.goal_tolerance, params_.replan)
                                       : missed_cusp(ahead.pose, *cmd.stopped_at, params_.replan);
      if (reason) {
        trigger(*reason);
        cmd = brake(ahead, m);
      }
    } else if (std::abs(m.speed_mps) >= stop && may_replan()) {
      const PathError e = pursuit_->path_error(estimate_);
      const TrackingErrors errors{e.cross_track_m, e.heading_error_rad, clearance_ahead(ahead)};
      ReplanParams bounds = params_.replan;
      bounds.min_clearance_m = clearance_bound_;
      const auto reason = corridor_exit(errors, bounds);
      if (reason && corridor_armed_) {
        trigger(*reason);
        cmd = brake(ahead, m);
      } else if (!reason && !corridor_armed_) {
        ReplanParams inner = params_.replan;  // back well inside the corridor: watch it again
        inner.max_cross_track_m *= 0.5;
        inner.max_heading_error_rad *= 0.5;
        corridor_armed_ = !corridor_exit(errors, inner);
      }
    }
    // Finished only once the car itself stands, not only the commands in flight.
    if (cmd.finished && std::abs(m.speed_mps) >= stop) cmd.finished = false;
  }
  compensator_.issued(cmd.speed_mps, cmd.steer_rad);
  last_ = cmd;
  if (perception_) {
    estimates_.emplace_back(now_s_, estimate_);
    while (estimates_.size() > 1 && now_s_ - estimates_.front().first > 1.0) estimates_.pop_front();
  }
  return cmd;
}

void Tracker::replace_path(const core::Path& path) {
  ++attempts_;
  pursuit_ = std::make_unique<PurePursuit>(path, scenario_.car, params_.controller, /*steer_first=*/true, clearance_);
  // A path from a pose already close to an obstacle: watch for it getting closer still.
  clearance_bound_ = std::min(params_.replan.min_clearance_m, std::max(0.0, clearance_(estimate_) - kClearanceSlack_m));
  mode_ = Mode::tracking;
  request_.reset();
  corridor_armed_ = true;
  held_ = false;
}

void Tracker::keep_path() {
  ++attempts_;
  pursuit_->halted();
  held_since_s_ = now_s_;  // still blocked: wait the whole time again before the next request
  mode_ = Mode::tracking;
  request_.reset();
  corridor_armed_ = false;
}

}  // namespace parkstack::controller
