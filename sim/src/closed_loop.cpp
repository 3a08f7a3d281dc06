#include "parkstack/sim/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <string_view>

#include "agent_world.hpp"
#include "parkstack/controller/safety.hpp"
#include "parkstack/controller/tracker.hpp"
#include "parkstack/core/contact.hpp"
#include "parkstack/core/random.hpp"
#include "parkstack/sim/car_model.hpp"
#include "parkstack/sim/world.hpp"

namespace parkstack::sim {

namespace {
std::string format(const char* fmt, double a, double b = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

// Time allowed to drive a path: 30 s, plus 4 s per metre at cruise speed 1 m/s,
// plus 3 s per cusp (a stop, the wheels turned lock to lock at standstill, a start).
double allowance_s(const core::Path& path) { return 30.0 + 4.0 * path.length() + 3.0 * path.cusp_count(); }

// The sensors: the true pose with Gaussian noise, speed and wheel angle exact.
controller::Measurement measure(const CarState& state, const Imperfections& imp, core::Rng& rng) {
  controller::Measurement m{state.pose, state.speed_mps, state.steer_rad};
  if (imp.position_noise_m > 0.0) {
    m.pose.x += imp.position_noise_m * rng.normal();
    m.pose.y += imp.position_noise_m * rng.normal();
  }
  if (imp.heading_noise_rad > 0.0) m.pose.heading = core::normalize_angle(m.pose.heading + imp.heading_noise_rad * rng.normal());
  return m;
}

// An agent is named as well as pointed to: "agent \"child\" (/agents/0)".
std::string describe_obstacle(const core::Scenario& s, const std::string& pointer) {
  constexpr std::string_view prefix = "/agents/";
  if (pointer.rfind(prefix, 0) != 0) return pointer;
  const std::size_t i = std::stoul(pointer.substr(prefix.size()));
  return "agent \"" + s.agents.at(i).name + "\" (" + pointer + ")";
}

// An agent that comes into the car where it stands, or into the end the car
// drives away from, is still a contact (a manoeuvre is judged on what touches
// it), but the reason says so: this is what judge() adds to it, or nothing.
std::string how_agent_came(const core::Scenario& s, const core::Trace& trace, const Eigen::Vector2d& agent_at) {
  constexpr double kStanding_mps = 0.05;
  const auto& last = trace.rows.back();
  if (std::abs(last.speed) < kStanding_mps) {
    std::size_t k = trace.rows.size() - 1;
    while (k > 0 && std::abs(trace.rows[k - 1].speed) < kStanding_mps) --k;
    return format(", the car standing still for %.2f s (the agent came into it)", last.t - trace.rows[k].t);
  }
  const core::FootprintBox b = core::footprint_box(core::without_margin(s.car));
  const double along = controller::in_car_frame(last.pose, agent_at).x();
  if ((along - 0.5 * (b.x_min + b.x_max)) * last.speed < 0.0)
    return format(", the car moving away from it at %.2f m/s (the agent came into it)", std::abs(last.speed));
  return "";
}
}  // namespace

Verdict judge(const core::Scenario& s, const core::Trace& trace, bool finished, double time_limit_s,
              double max_cross_track_m, const std::string& contact_with, const std::string& contact_how) {
  Verdict v;
  v.max_cross_track_m = max_cross_track_m;
  if (trace.rows.empty()) {
    v.reasons.push_back("empty trace");
    return v;
  }
  v.min_clearance_m = std::numeric_limits<double>::infinity();
  const core::TraceRow* first_contact = nullptr;
  for (std::size_t i = 0; i < trace.rows.size(); ++i) {
    const auto& r = trace.rows[i];
    v.min_clearance_m = std::min(v.min_clearance_m, r.clearance);
    if (r.contact) {
      ++v.contacts;
      if (!first_contact) first_contact = &r;
    }
    if (i > 0) v.distance_driven_m += core::distance(trace.rows[i - 1].pose, r.pose);
  }
  v.manoeuvre = manoeuvre_metrics(trace, s.car.wheelbase);
  v.gear_changes = v.manoeuvre.gear_changes;
  const auto& last = trace.rows.back();
  v.duration_s = last.t;
  v.final_position_error_m = core::distance(last.pose, s.goal);
  v.final_heading_error_rad = core::heading_difference(last.pose.heading, s.goal.heading);
  if (first_contact) {
    // A crash is a crash: the run ended there, and nothing else is asked of it.
    v.contact_time_s = first_contact->t;
    if (contact_with.empty()) {
      const auto found = core::contacts(core::without_margin(s.car), s.bounds, s.obstacles, first_contact->pose);
      v.contact_obstacle = found.empty() ? "an obstacle" : found.front().obstacle;
    } else {
      v.contact_obstacle = contact_with;
    }
    v.reasons.push_back("contact with " + describe_obstacle(s, v.contact_obstacle) +
                        format(" at t = %.2f s", first_contact->t) + contact_how + ": the run ended there");
    return v;
  }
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
                          const SimParams& params, const controller::ReplanParams& replan, const Replanner& replanner) {
  RunResult out;
  World world(s);
  const Imperfections& imp = params.imperfections;
  std::optional<detail::AgentWorld> agents;
  if (!s.agents.empty()) agents.emplace(s, params, world);
  controller::TrackerParams tp;
  tp.controller = cp;
  tp.replan = replan;
  tp.dt_s = params.dt_s;
  tp.controller.actuation_delay_s = imp.actuation_delay_s;  // the actuators, as calibrated
  tp.controller.speed_lag_s = imp.speed_lag_s;
  tp.filter.position_sigma_m = imp.position_noise_m;
  tp.filter.heading_sigma_rad = imp.heading_noise_rad;
  tp.safety = params.safety;
  if (agents) tp.sensing_latency_s = agents->sensing_latency_s(params.dt_s, imp.actuation_delay_s);
  controller::Tracker tracker(path, s, tp, [&world](const core::Pose& p) { return world.probe(p).clearance_m; });
  if (agents) agents->equip(tracker);
  const Actuators actuators{cp.max_steer_rate_radps, imp.speed_lag_s};
  core::Rng rng(imp.seed);
  double limit = params.time_limit_s > 0.0 ? params.time_limit_s : allowance_s(path);

  CarState state;
  state.pose = path.empty() ? s.init : path.points.front().pose;
  const auto delay_steps = static_cast<std::size_t>(std::lround(imp.actuation_delay_s / params.dt_s));
  std::deque<std::pair<double, double>> pending(delay_steps, {0.0, 0.0});  // (speed, steer) in flight
  double max_cte = 0.0;
  bool finished = false;
  int replans = 0;
  std::vector<std::string> replan_log;  // one line per request
  int safety_stops = 0, agent_replans = 0;
  double held_s = 0.0;
  bool was_held = false;
  auto record = [&](double t, const controller::Command& cmd, const controller::PathError& e) {
    Probe probe = world.probe(state.pose);
    if (agents) {
      out.agent_rows.push_back(agents->move(t, state.pose, cmd.gear));
      probe.contact = probe.contact || agents->touched().has_value();
      const auto* seen = tracker.perception();
      out.sensing.push_back({seen ? seen->points_now(t) : std::vector<Eigen::Vector2d>{}, tracker.held()});
      if (tracker.held()) {
        held_s += t > 0.0 ? params.dt_s : 0.0;
        if (!was_held) ++safety_stops;
      }
      was_held = tracker.held();
    }
    out.trace.rows.push_back({t, state.pose, state.speed_mps, state.steer_rad, cmd.gear, probe.clearance_m,
                              probe.contact, cmd.steer_rad, e.cross_track_m, e.heading_error_rad, replans});
    out.lookahead.push_back(cmd.lookahead);
    return probe.contact;
  };
  controller::Command start;
  start.gear = path.empty() ? 1 : static_cast<int>(path.points.front().direction);
  start.lookahead = state.pose.position();
  record(0.0, start, tracker.path_error(state.pose));

  std::int64_t k = 0;  // steps driven
  while (static_cast<double>(k) * params.dt_s < limit - 0.5 * params.dt_s) {
    const double t = static_cast<double>(k) * params.dt_s;
    if (agents) {
      tracker.perceive(t, agents->sense(k, t, state.pose));
      if (params.record_beams && agents->fired_at(k)) out.beams.push_back({out.trace.rows.size() - 1, agents->rays()});
    }
    const controller::Command cmd = tracker.update(measure(state, imp, rng));
    if (cmd.finished) {
      finished = true;
      break;
    }
    if (const auto& why = tracker.replan_request()) {
      std::string line = format("t = %.2f s: ", t) + *why;
      if (tracker.held()) ++agent_replans;  // asked because something seen stands in the way
      const core::Obstacles seen = tracker.seen_obstacles();
      const ReplanOutcome outcome = replanner ? replanner(tracker.estimate(), seen) : ReplanOutcome{{}, "no planner"};
      if (outcome.path && !outcome.path->empty()) {
        tracker.replace_path(*outcome.path);
        out.replanned.push_back(*outcome.path);
        ++replans;
        if (params.time_limit_s <= 0.0) limit = t + allowance_s(*outcome.path);
        line += format(": replanned (%.2f m)", outcome.path->length());
        if (!seen.empty())
          line += " around " + std::to_string(seen.circles.size()) + (seen.circles.size() == 1 ? " point" : " points") +
                  " the sensors saw";
      } else {
        const bool blocked = tracker.held();
        tracker.keep_path();
        line += ": no new path (" + outcome.failure + (blocked ? "), waits on its path" : "), drove on");
      }
      replan_log.push_back(line);
      continue;  // the new path is tracked from this same instant
    }
    pending.emplace_back(cmd.speed_mps, cmd.steer_rad);
    const auto [speed, steer] = pending.front();
    pending.pop_front();
    state = step(state, speed, steer, s.car, actuators, params.dt_s);
    ++k;
    const controller::PathError e = tracker.path_error(state.pose);
    max_cte = std::max(max_cte, e.cross_track_m);
    if (record(static_cast<double>(k) * params.dt_s, cmd, e)) break;  // contact ends the run
  }
  // A static obstacle touched in the same step is named first: the map's contact is the one judge finds.
  const bool static_contact = !out.trace.rows.empty() && out.trace.rows.back().contact &&
                              !core::contacts(core::without_margin(s.car), s.bounds, s.obstacles, out.trace.rows.back().pose).empty();
  const bool agent_contact = agents && agents->touched() && !static_contact;
  const std::string touched = agent_contact ? "/agents/" + std::to_string(*agents->touched()) : "";
  const std::string how = agent_contact ? how_agent_came(s, out.trace, out.agent_rows.back()[*agents->touched()].pose.position()) : "";
  out.verdict = judge(s, out.trace, finished, limit, max_cte, touched, how);
  out.verdict.replans = replans;
  out.verdict.replan_log = std::move(replan_log);
  out.verdict.safety_stops = safety_stops;
  out.verdict.agent_replans = agent_replans;
  out.verdict.held_s = held_s;
  if (agents) out.verdict.agents = agents->outcomes(out.agent_rows, params.dt_s, out.trace.rows.back().t, agent_contact);
  if (agent_contact) out.verdict.agents.at(*agents->touched()).contact_speed_mps = out.trace.rows.back().speed;
  if (!finished && tracker.held() && !out.verdict.contact_time_s)
    out.verdict.reasons.insert(out.verdict.reasons.begin(),  // the cause first, then what it left undone
                               format("held at the end: the way was blocked for the last %.1f s", tracker.held_for_s()));
  return out;
}

}  // namespace parkstack::sim
