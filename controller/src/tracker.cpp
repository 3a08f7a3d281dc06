#include "parkstack/controller/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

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
