#include "run_media.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "flag_checks.hpp"
#include "parkstack/core/error.hpp"
#include "parkstack/render/scene.hpp"
#include "parkstack/render/video.hpp"

namespace parkstack::app {

namespace {

// The layers every frame shares: the tree and the paths, from the planner or the plan file.
render::SceneLayers plan_layers(const RunPictures& run, const MediaOptions& o) {
  render::SceneLayers L;
  L.title = run.scenario.name;
  L.grid = o.grid;
  if (run.result.plan) {
    L.tree = run.result.plan->tree_edges;
    L.path = run.result.plan->path;
    L.path_before_opt = run.result.plan->path_before_opt;
  } else {
    L.tree = run.external.tree;
    L.path = run.external.path;
    L.path_before_opt = run.external.path_before_opt;
  }
  return L;
}

// What changes from frame to frame, at trace row k: what was driven so far, the car, the HUD.
render::SceneLayers frame_layers(const RunPictures& run, std::size_t k, bool last, double playback_speed) {
  const sim::RunResult& ex = *run.result.execution;
  const auto& row = ex.trace.rows[k];
  render::SceneLayers L;
  L.title = run.scenario.name;
  for (std::size_t i = 0; i <= k; ++i) L.trace.push_back(ex.trace.rows[i].pose);
  L.car = row.pose;
  L.steer_rad = row.steer;
  L.lookahead = ex.lookahead[k];
  auto item = [](const char* fmt, auto... v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v...);
    return std::string(buf);
  };
  L.hud = {item("t %.2f s", row.t), item("speed %+.2f m/s", row.speed), item("gear %s", row.gear > 0 ? "D" : "R"),
           item("steer %+.3f rad", row.steer), item("clearance %.3f m", row.clearance)};
  if (row.replans > 0) L.hud.push_back(item("replans %d", row.replans));
  if (playback_speed > 0) L.hud.push_back(item("video at %gx speed", playback_speed));
  if (last) L.verdict = run.result.pass;
  return L;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return out;
}

std::string cell(const std::optional<double>& v, const char* fmt) {
  if (!v) return "&mdash;";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, *v);
  return buf;
}

}  // namespace

void add_media_flags(CLI::App& app, MediaFlags& m) {
  app.add_option("--backend", m.backend, "Off-screen GL")->check(name_check({"osmesa", "egl"}));
  app.add_option("--fps", m.fps, "Video frame rate")->check(CLI::Range(1.0, 120.0));
  app.add_option("--playback-speed", m.playback_speed, "Simulated seconds per video second")->check(CLI::Range(0.1, 100.0));
  app.add_option("--width", m.width, "Frame width (px, even)")->check(CLI::Range(16, 3840));
  app.add_flag("--grid", m.grid, "Draw a metric grid with coordinates");
  app.add_option("--height", m.height, "Frame height (px, even)")->check(CLI::Range(16, 2160));
}

MediaOptions to_media_options(const MediaFlags& f) {
  if (f.width % 2 || f.height % 2)
    throw core::InputError("command line", "--width/--height", "yuv420p video needs an even width and height, got " +
                                                                   std::to_string(f.width) + "x" + std::to_string(f.height));
  return {*render::parse_backend(f.backend), f.width, f.height, f.fps, f.playback_speed, f.grid};
}

int write_video(const RunPictures& run, const std::string& file, const MediaOptions& o) {
  const sim::RunResult& ex = *run.result.execution;
  if (ex.trace.rows.empty()) throw core::InputError(file, "", "nothing to render: the trace is empty");
  auto gl = render::create_context(o.backend);
  render::VideoWriter video(file, o.width, o.height, o.fps);
  render::SceneRenderer renderer(*gl, run.scenario, plan_layers(run, o), o.width, o.height);
  const double dt = ex.trace.rows.size() > 1 ? ex.trace.rows[1].t - ex.trace.rows[0].t : 0.01;
  const double duration = ex.trace.rows.back().t;
  const int moving = static_cast<int>(std::ceil(duration / o.playback_speed * o.fps)) + 1;
  const int hold = static_cast<int>(o.fps);  // one second on the final frame and its verdict
  for (int f = 0; f < moving + hold; ++f) {
    const double t = std::min(duration, f * o.playback_speed / o.fps);
    const auto k = std::min(ex.trace.rows.size() - 1, static_cast<std::size_t>(std::lround(t / dt)));
    video.write(renderer.render(frame_layers(run, k, f >= moving - 1, o.playback_speed)));
  }
  video.close();
  return video.frames();
}

void write_report(const RunPictures& run, const std::string& dir, const MediaOptions& o) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw core::InputError(dir, "", "cannot create the directory: " + ec.message());
  const core::Scenario& s = run.scenario;
  const stack::RunResult& r = run.result;
  {
    auto gl = render::create_context(o.backend);
    render::SceneLayers scene;
    scene.title = s.name;
    scene.car = s.init;
    render::write_png(render::render_scene(*gl, s, scene, o.width, o.height), (fs::path(dir) / "scenario.png").string());
    render::SceneLayers plan = plan_layers(run, o);
    if (!r.driven()) {  // the tree that was grown, and why nothing was driven
      plan.verdict = false;
      plan.hud = {r.reasons.empty() ? "not driven" : r.reasons.front()};
      plan.car = s.init;
    }
    render::write_png(render::render_scene(*gl, s, plan, o.width, o.height), (fs::path(dir) / "plan.png").string());
    if (r.driven()) {
      render::SceneRenderer final_frame(*gl, s, plan_layers(run, o), o.width, o.height);
      render::write_png(final_frame.render(frame_layers(run, r.execution->trace.rows.size() - 1, true, 0.0)),
                        (fs::path(dir) / "final.png").string());
    }
  }
  if (r.driven()) write_video(run, (fs::path(dir) / "run.mp4").string(), o);

  std::ofstream html(fs::path(dir) / "index.html");
  html << "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>parkstack: " << html_escape(s.name)
       << "</title>\n<style>body{font-family:sans-serif;max-width:1320px;margin:auto}img,video{max-width:100%}"
          "table{border-collapse:collapse}td{padding:2px 12px;border-bottom:1px solid #ddd}"
          ".pass{color:#080}.fail{color:#c00}</style></head><body>\n"
       << "<h1>" << html_escape(s.name) << ": <span class=\"" << (r.pass ? "pass\">PASS" : "fail\">FAIL") << "</span></h1>\n";
  if (!r.reasons.empty()) {
    html << "<ul>";
    for (const auto& reason : r.reasons) html << "<li>" << html_escape(reason) << "</li>";
    html << "</ul>\n";
  }
  const sim::Verdict* v = r.driven() ? &r.execution->verdict : nullptr;
  auto metric = [&](auto member) { return v ? std::optional<double>(static_cast<double>(v->*member)) : std::nullopt; };
  auto row = [&](const char* name, const std::string& value) {
    html << "<tr><td>" << name << "</td><td>" << value << "</td></tr>\n";
  };
  html << "<h2>Metrics</h2><table>\n";
  if (r.plan) {
    row("plan status", planner::to_string(r.plan->status));
    row("path cost (m)", cell(r.plan->cost_m, "%.2f"));
    row("path cost before optimisation (m)", cell(r.plan->cost_before_opt_m, "%.2f"));
    row("time to first path (s)", cell(r.plan->stats.time_to_first_path_s, "%.4f"));
    row("planner iterations", cell(static_cast<double>(r.plan->stats.iterations), "%.0f"));
  } else {
    row("plan", "from a file");
  }
  row("plan check", r.check.pass ? "pass" : "fail");
  row("final position error (m)", cell(metric(&sim::Verdict::final_position_error_m), "%.4f"));
  row("final heading error (rad)", cell(metric(&sim::Verdict::final_heading_error_rad), "%.4f"));
  row("minimum clearance (m)", cell(metric(&sim::Verdict::min_clearance_m), "%.3f"));
  row("steps in contact", cell(metric(&sim::Verdict::contacts), "%.0f"));
  row("max cross-track error (m)", cell(metric(&sim::Verdict::max_cross_track_m), "%.3f"));
  row("duration (s)", cell(metric(&sim::Verdict::duration_s), "%.2f"));
  row("gear changes", cell(metric(&sim::Verdict::gear_changes), "%.0f"));
  row("distance driven (m)", cell(metric(&sim::Verdict::distance_driven_m), "%.2f"));
  html << "</table>\n";
  if (r.driven()) html << "<h2>Run</h2>\n<video src=\"run.mp4\" controls muted></video>\n";
  html << "<h2>Scenario</h2>\n<img src=\"scenario.png\" alt=\"scenario\">\n"
       << "<h2>Plan: tree, path before (orange) and after optimisation</h2>\n<img src=\"plan.png\" alt=\"plan\">\n";
  if (r.driven()) html << "<h2>Final frame</h2>\n<img src=\"final.png\" alt=\"final frame\">\n";
  html << "</body></html>\n";
  if (!html) throw core::InputError((fs::path(dir) / "index.html").string(), "", "cannot be written");
}

}  // namespace parkstack::app
