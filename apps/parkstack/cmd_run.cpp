// `parkstack run FILE [opts] [--out DIR]`: plan, execute in closed loop, judge.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "plan_io.hpp"
#include "plan_options.hpp"
#include "run_media.hpp"
#include "parkstack/core/error.hpp"
#include "parkstack/scenarios/load.hpp"
#include "parkstack/sim/closed_loop.hpp"

namespace parkstack::app {

namespace {

std::string trace_csv(const core::Trace& trace, const Eigen::Vector2d& offset) {
  std::ostringstream out;
  out.precision(10);
  out << "t,x,y,heading,speed,steer,gear,clearance,contact\n";
  for (const auto& r : trace.rows)
    out << r.t << ',' << r.pose.x + offset.x() << ',' << r.pose.y + offset.y() << ',' << r.pose.heading << ','
        << r.speed << ',' << r.steer << ',' << r.gear << ',' << r.clearance << ',' << (r.contact ? 1 : 0) << '\n';
  return out.str();
}

std::string verdict_json(const sim::Verdict& v) {
  nlohmann::json j;
  j["pass"] = v.pass;
  j["reasons"] = v.reasons;
  j["final_position_error_m"] = v.final_position_error_m;
  j["final_heading_error_rad"] = v.final_heading_error_rad;
  j["min_clearance_m"] = v.min_clearance_m;
  j["contacts"] = v.contacts;
  j["duration_s"] = v.duration_s;
  j["gear_changes"] = v.gear_changes;
  j["max_cross_track_m"] = v.max_cross_track_m;
  j["distance_driven_m"] = v.distance_driven_m;
  return j.dump(2) + "\n";
}

struct RunOptions {
  std::string file, out, video, report, backend = "osmesa";
  MediaOptions media;
  PlanFlags flags;
  controller::ControllerParams controller;
  sim::SimParams sim;
  bool no_steer_in_place = false;
  double radius_factor = 1.1;
  double plan_margin_m = 0.05;
};

// The field behind each scenario key (scenarios/README.md).
void apply_overrides(const core::Scenario& s, controller::ControllerParams& c, sim::Imperfections& imp) {
  const std::pair<const char*, double*> controller_fields[] = {
      {"lookahead_min_m", &c.lookahead_min_m},   {"lookahead_max_m", &c.lookahead_max_m},
      {"lookahead_gain_s", &c.lookahead_gain_s}, {"cruise_speed_mps", &c.cruise_speed_mps},
      {"max_accel_mps2", &c.max_accel_mps2},     {"max_decel_mps2", &c.max_decel_mps2},
      {"max_steer_rate_radps", &c.max_steer_rate_radps}, {"creep_speed_mps", &c.creep_speed_mps}};
  for (const auto& [key, field] : controller_fields)
    if (const auto it = s.controller_overrides.find(key); it != s.controller_overrides.end()) *field = it->second;
  if (const auto it = s.controller_overrides.find("steer_in_place"); it != s.controller_overrides.end())
    c.steer_in_place = it->second != 0.0;
  const std::pair<const char*, double*> imperfection_fields[] = {
      {"position_noise_m", &imp.position_noise_m}, {"heading_noise_rad", &imp.heading_noise_rad},
      {"actuation_delay_s", &imp.actuation_delay_s}, {"speed_lag_s", &imp.speed_lag_s}};
  for (const auto& [key, field] : imperfection_fields)
    if (const auto it = s.imperfection_overrides.find(key); it != s.imperfection_overrides.end()) *field = it->second;
}

// Only the flags actually given override the scenario's settings.
void apply_given_flags(const CLI::App& app, const RunOptions& o, controller::ControllerParams& c, sim::SimParams& sp) {
  auto given = [&](const char* flag) { return app.count(flag) > 0; };
  const auto& f = o.controller;
  if (given("--cruise-speed")) c.cruise_speed_mps = f.cruise_speed_mps;
  if (given("--lookahead-min")) c.lookahead_min_m = f.lookahead_min_m;
  if (given("--lookahead-max")) c.lookahead_max_m = f.lookahead_max_m;
  if (given("--max-accel")) c.max_accel_mps2 = f.max_accel_mps2;
  if (given("--max-decel")) c.max_decel_mps2 = f.max_decel_mps2;
  if (given("--steer-rate")) c.max_steer_rate_radps = f.max_steer_rate_radps;
  if (o.no_steer_in_place) c.steer_in_place = false;
  sp.dt_s = o.sim.dt_s;
  sp.time_limit_s = o.sim.time_limit_s;
  const auto& i = o.sim.imperfections;
  if (given("--noise-position")) sp.imperfections.position_noise_m = i.position_noise_m;
  if (given("--noise-heading")) sp.imperfections.heading_noise_rad = i.heading_noise_rad;
  if (given("--delay")) sp.imperfections.actuation_delay_s = i.actuation_delay_s;
  if (given("--speed-lag")) sp.imperfections.speed_lag_s = i.speed_lag_s;
}

}  // namespace

Action add_run(CLI::App& app) {
  using Options = RunOptions;
  auto o = std::make_shared<Options>();
  app.add_option("file", o->file, "Scenario file")->required();
  app.add_option("--out", o->out, "Write plan.json, trace.csv and verdict.json into this directory");
  app.add_option("--video", o->video, "Render the run to this MP4 (H.264, via ffmpeg)");
  app.add_option("--report", o->report, "Write an HTML report (images, video, metrics) into this directory");
  app.add_option("--backend", o->backend, "Off-screen GL: osmesa | egl")->check(CLI::IsMember({"osmesa", "egl"}));
  app.add_option("--fps", o->media.fps, "Video frame rate")->check(CLI::Range(1.0, 120.0));
  app.add_option("--playback-speed", o->media.playback_speed, "Simulated seconds per video second")->check(CLI::Range(0.1, 100.0));
  app.add_option("--width", o->media.width, "Frame width (px, even)")->check(CLI::Range(64, 3840));
  app.add_option("--height", o->media.height, "Frame height (px, even)")->check(CLI::Range(64, 2160));
  add_plan_flags(app, o->flags);
  app.add_option("--plan-radius-factor", o->radius_factor,
                 "Plan with the turning radius times this, to leave the tracker steering authority")
      ->check(CLI::Range(1.0, 2.0));
  app.add_option("--plan-margin", o->plan_margin_m, "Plan with this much extra safety margin (m) for tracking errors")
      ->check(CLI::Range(0.0, 1.0));
  auto& c = o->controller;
  app.add_option("--cruise-speed", c.cruise_speed_mps, "Controller cruise speed (m/s)")->check(CLI::PositiveNumber);
  app.add_option("--lookahead-min", c.lookahead_min_m, "Pure-pursuit lookahead minimum (m)")->check(CLI::PositiveNumber);
  app.add_option("--lookahead-max", c.lookahead_max_m, "Pure-pursuit lookahead maximum (m)")->check(CLI::PositiveNumber);
  app.add_option("--max-accel", c.max_accel_mps2, "Acceleration limit (m/s^2)")->check(CLI::PositiveNumber);
  app.add_option("--max-decel", c.max_decel_mps2, "Deceleration limit (m/s^2)")->check(CLI::PositiveNumber);
  app.add_option("--steer-rate", c.max_steer_rate_radps, "Steering-rate limit (rad/s)")->check(CLI::PositiveNumber);
  app.add_flag("--no-steer-in-place", o->no_steer_in_place, "Do not wait for the wheels at cusps");
  auto& imp = o->sim.imperfections;
  app.add_option("--dt", o->sim.dt_s, "Simulation step (s)")->check(CLI::Range(1e-4, 0.1));
  app.add_option("--time-limit", o->sim.time_limit_s, "Execution time limit (s); 0: from the path length")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--noise-position", imp.position_noise_m, "Std dev of measured position (m)")->check(CLI::NonNegativeNumber);
  app.add_option("--noise-heading", imp.heading_noise_rad, "Std dev of measured heading (rad)")->check(CLI::NonNegativeNumber);
  app.add_option("--delay", imp.actuation_delay_s, "Actuation delay (s)")->check(CLI::Range(0.0, 2.0));
  app.add_option("--speed-lag", imp.speed_lag_s, "Speed-tracking time constant (s)")->check(CLI::Range(0.0, 5.0));
  return [o, &app] {
    const core::Scenario s = scenarios::load(o->file);
    // Defaults, then the scenario's own settings, then the flags given on the command line.
    controller::ControllerParams cp;
    sim::SimParams sp;
    apply_overrides(s, cp, sp.imperfections);
    apply_given_flags(app, *o, cp, sp);
    if (cp.lookahead_min_m > cp.lookahead_max_m)
      throw core::InputError(o->file, "/controller/lookahead_min_m", "must not exceed lookahead_max_m (or --lookahead-max)");
    const planner::PlannerOptions options = to_options(o->flags, s);
    planner::PlannerOptions with_tree = options;
    with_tree.record_tree = true;
    // Plan for a car that turns a little wider and is a little larger than the
    // real one: RS paths drive at full lock, and a tracker at full lock has no
    // steering left to correct with; the margin leaves it room to err.
    core::Scenario planning = s;
    planning.car.min_turning_radius *= o->radius_factor;
    planning.car.safety_margin += o->plan_margin_m;
    const planner::PlanResult plan = planner::plan(planning, with_tree);
    std::filesystem::path out_dir;
    if (!o->out.empty()) {
      out_dir = o->out;
      std::error_code ec;
      std::filesystem::create_directories(out_dir, ec);
      if (ec) throw core::InputError(o->out, "", "cannot create the directory: " + ec.message());
      write_text((out_dir / "plan.json").string(), plan_to_json(plan, options, s));
    }
    if (plan.status != planner::PlanStatus::found) {
      std::cout << s.name << ": FAIL: no path (" << plan_summary(plan) << ")\n";
      return 1;
    }
    sp.imperfections.seed = options.seed;
    const sim::RunResult run = sim::run_closed_loop(s, plan.path, cp, sp);
    if (!out_dir.empty()) {
      write_text((out_dir / "trace.csv").string(), trace_csv(run.trace, s.origin_offset));
      write_text((out_dir / "verdict.json").string(), verdict_json(run.verdict));
    }
    MediaOptions media = o->media;
    media.backend = *render::parse_backend(o->backend);
    if (!o->video.empty()) {
      const int frames = write_video(s, plan, run, o->video, media);
      std::cout << o->video << ": " << frames << " frames at " << media.fps << " fps\n";
    }
    if (!o->report.empty()) {
      write_report(s, plan, run, o->report, media);
      std::cout << o->report << "/index.html: the report\n";
    }
    const auto& v = run.verdict;
    std::printf("%s: %s: final error %.3f m / %.4f rad, min clearance %.3f m, %d contacts, %.1f s, %d gear changes%s%s\n",
                s.name.c_str(), v.pass ? "PASS" : "FAIL", v.final_position_error_m, v.final_heading_error_rad,
                v.min_clearance_m, v.contacts, v.duration_s, v.gear_changes, v.pass ? "" : "; ",
                v.pass ? "" : v.reasons.front().c_str());
    return v.pass ? 0 : 1;
  };
}

}  // namespace parkstack::app
