#include "parkstack/sim/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>

#include "parkstack/core/random.hpp"
#include "parkstack/sim/car_model.hpp"
#include "parkstack/sim/world.hpp"

namespace parkstack::sim {

namespace {
std::string format(const char* fmt, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}
}  // namespace

Verdict judge(const core::Scenario& s, const core::Trace& trace, bool finished, double time_limit_s,
              double max_cross_track_m) {
  Verdict v;
  v.max_cross_track_m = max_cross_track_m;
  if (trace.rows.empty()) {
    v.reasons.push_back("empty trace");
    return v;
  }
  v.min_clearance_m = std::numeric_limits<double>::infinity();
  double first_contact = -1.0;
  for (std::size_t i = 0; i < trace.rows.size(); ++i) {
    const auto& r = trace.rows[i];
    v.min_clearance_m = std::min(v.min_clearance_m, r.clearance);
    if (r.contact) {
      ++v.contacts;
      if (first_contact < 0.0) first_contact = r.t;
    }
    if (i > 0) {
      v.distance_driven_m += core::distance(trace.rows[i - 1].pose, r.pose);
      if (r.gear != trace.rows[i - 1].gear) ++v.gear_changes;
    }
  }
  const auto& last = trace.rows.back();
  v.duration_s = last.t;
  v.final_position_error_m = core::distance(last.pose, s.goal);
  v.final_heading_error_rad = core::heading_difference(last.pose.heading, s.goal.heading);
  if (v.contacts > 0)
    v.reasons.push_back(format("contact with an obstacle at t = %.2f s (%.0f steps in contact)", first_contact, v.contacts));
  if (v.final_position_error_m > s.goal_tolerance.position_m)
    v.reasons.push_back(format("final position error %.3f m > tolerance %.3f m", v.final_position_error_m, s.goal_tolerance.position_m));
  if (v.final_heading_error_rad > s.goal_tolerance.heading_rad)
    v.reasons.push_back(format("final heading error %.4f rad > tolerance %.4f rad", v.final_heading_error_rad, s.goal_tolerance.heading_rad));
  if (std::abs(last.speed) > 0.01) v.reasons.push_back(format("not stopped at the end (speed %.3f m/s)", last.speed));
  if (!finished) v.reasons.push_back(format("stuck: time limit of %.1f s reached before the end of the path", time_limit_s));
  v.pass = v.reasons.empty();
  return v;
}

RunResult run_closed_loop(const core::Scenario& s, const core::Path& path, const controller::ControllerParams& cp,
                          const SimParams& params) {
  RunResult out;
  World world(s);
  controller::PurePursuit pursuit(path, s.car, cp);
  const Actuators actuators{cp.max_steer_rate_radps, params.imperfections.speed_lag_s};
  const Imperfections& imp = params.imperfections;
  core::Rng rng(imp.seed);
  const double limit = params.time_limit_s > 0.0 ? params.time_limit_s : 30.0 + 4.0 * path.length();

  CarState state;
  state.pose = path.empty() ? s.init : path.points.front().pose;
  const auto delay_steps = static_cast<std::size_t>(std::lround(imp.actuation_delay_s / params.dt_s));
  std::deque<std::pair<double, double>> pending(delay_steps, {0.0, 0.0});  // (speed, steer) in flight
  double max_cte = 0.0;
  bool finished = false;
  auto record = [&](double t, int gear, const Eigen::Vector2d& lookahead) {
    const Probe probe = world.probe(state.pose);
    out.trace.rows.push_back({t, state.pose, state.speed_mps, state.steer_rad, gear, probe.clearance_m, probe.contact});
    out.lookahead.push_back(lookahead);
  };
  record(0.0, path.empty() ? 1 : static_cast<int>(path.points.front().direction), state.pose.position());

  const auto max_steps = static_cast<std::int64_t>(std::ceil(limit / params.dt_s));
  for (std::int64_t k = 1; k <= max_steps; ++k) {
    core::Pose measured = state.pose;
    if (imp.position_noise_m > 0.0) {
      measured.x += imp.position_noise_m * rng.normal();
      measured.y += imp.position_noise_m * rng.normal();
    }
    if (imp.heading_noise_rad > 0.0) measured.heading = core::normalize_angle(measured.heading + imp.heading_noise_rad * rng.normal());
    const controller::Command cmd = pursuit.update(measured, state.speed_mps, state.steer_rad, params.dt_s);
    max_cte = std::max(max_cte, pursuit.cross_track_error(state.pose));
    if (cmd.finished) {
      finished = true;
      break;
    }
    pending.emplace_back(cmd.speed_mps, cmd.steer_rad);
    const auto [speed, steer] = pending.front();
    pending.pop_front();
    state = step(state, speed, steer, s.car, actuators, params.dt_s);
    record(static_cast<double>(k) * params.dt_s, cmd.gear, cmd.lookahead);
  }
  out.verdict = judge(s, out.trace, finished, limit, max_cte);
  return out;
}

}  // namespace parkstack::sim
