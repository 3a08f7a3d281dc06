#include "run_media.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "parkstack/core/error.hpp"
#include "parkstack/render/scene.hpp"
#include "parkstack/render/video.hpp"

namespace parkstack::app {

namespace {

render::SceneLayers plan_layers(const core::Scenario& s, const planner::PlanResult& plan) {
  render::SceneLayers L;
  L.title = s.name;
  L.tree = plan.tree_edges;
  L.path = plan.path;
  L.path_before_opt = plan.path_before_opt;
  return L;
}

// What changes from frame to frame, at trace row k: what was driven so far, the car, the HUD.
render::SceneLayers frame_layers(const core::Scenario& s, const sim::RunResult& run, std::size_t k, bool last) {
  const auto& row = run.trace.rows[k];
  render::SceneLayers L;
  L.title = s.name;
  for (std::size_t i = 0; i <= k; ++i) L.trace.push_back(run.trace.rows[i].pose);
  L.car = row.pose;
  L.steer_rad = row.steer;
  L.lookahead = run.lookahead[k];
  char line[160];
  std::snprintf(line, sizeof line, "t %6.2f s   speed %+5.2f m/s   gear %s   steer %+6.3f rad   clearance %.3f m", row.t,
                row.speed, row.gear > 0 ? "D" : "R", row.steer, row.clearance);
  L.hud = {line};
  if (last) L.verdict = run.verdict.pass;
  return L;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return out;
}

}  // namespace

int write_video(const core::Scenario& s, const planner::PlanResult& plan, const sim::RunResult& run,
                const std::string& file, const MediaOptions& o) {
  if (run.trace.rows.empty()) throw core::InputError(file, "", "nothing to render: the trace is empty");
  try {
    auto gl = render::create_context(o.backend);
    render::VideoWriter video(file, o.width, o.height, o.fps);
    const render::SceneLayers base = plan_layers(s, plan);
    render::SceneRenderer renderer(*gl, s, base, o.width, o.height);
    const double dt = run.trace.rows.size() > 1 ? run.trace.rows[1].t - run.trace.rows[0].t : 0.01;
    const double duration = run.trace.rows.back().t;
    const int moving = static_cast<int>(std::ceil(duration / o.playback_speed * o.fps)) + 1;
    const int hold = static_cast<int>(o.fps);  // one second on the final frame and its verdict
    for (int f = 0; f < moving + hold; ++f) {
      const double t = std::min(duration, f * o.playback_speed / o.fps);
      const auto k = std::min(run.trace.rows.size() - 1, static_cast<std::size_t>(std::lround(t / dt)));
      video.write(renderer.render(frame_layers(s, run, k, f >= moving - 1)));
    }
    video.close();
    return video.frames();
  } catch (const std::runtime_error& e) {
    throw core::InputError(file, "", e.what());
  }
}

void write_report(const core::Scenario& s, const planner::PlanResult& plan, const sim::RunResult& run,
                  const std::string& dir, const MediaOptions& o) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw core::InputError(dir, "", "cannot create the directory: " + ec.message());
  try {
    {
      auto gl = render::create_context(o.backend);
      render::SceneLayers scene;
      scene.title = s.name;
      scene.car = s.init;
      render::write_png(render::render_scene(*gl, s, scene, o.width, o.height), (fs::path(dir) / "scenario.png").string());
      render::write_png(render::render_scene(*gl, s, plan_layers(s, plan), o.width, o.height), (fs::path(dir) / "plan.png").string());
      render::SceneRenderer final_frame(*gl, s, plan_layers(s, plan), o.width, o.height);
      render::write_png(final_frame.render(frame_layers(s, run, run.trace.rows.size() - 1, true)),
                        (fs::path(dir) / "final.png").string());
    }
  } catch (const std::runtime_error& e) {
    throw core::InputError(dir, "", e.what());
  }
  write_video(s, plan, run, (fs::path(dir) / "run.mp4").string(), o);

  const auto& v = run.verdict;
  std::ofstream html(fs::path(dir) / "index.html");
  html << "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>parkstack: " << html_escape(s.name)
       << "</title>\n<style>body{font-family:sans-serif;max-width:1320px;margin:auto}img,video{max-width:100%}"
          "table{border-collapse:collapse}td{padding:2px 12px;border-bottom:1px solid #ddd}"
          ".pass{color:#080}.fail{color:#c00}</style></head><body>\n"
       << "<h1>" << html_escape(s.name) << ": <span class=\"" << (v.pass ? "pass\">PASS" : "fail\">FAIL") << "</span></h1>\n";
  if (!v.pass) {
    html << "<ul>";
    for (const auto& r : v.reasons) html << "<li>" << html_escape(r) << "</li>";
    html << "</ul>\n";
  }
  char buf[64];
  auto row = [&](const char* name, double value, const char* fmt) {
    std::snprintf(buf, sizeof buf, fmt, value);
    html << "<tr><td>" << name << "</td><td>" << buf << "</td></tr>\n";
  };
  html << "<h2>Metrics</h2><table>\n";
  html << "<tr><td>plan status</td><td>" << planner::to_string(plan.status) << "</td></tr>\n";
  row("path cost (m)", plan.cost_m, "%.2f");
  row("path cost before optimisation (m)", plan.cost_before_opt_m, "%.2f");
  row("time to first path (s)", plan.stats.time_to_first_path_s, "%.4f");
  row("planner iterations", static_cast<double>(plan.stats.iterations), "%.0f");
  row("final position error (m)", v.final_position_error_m, "%.4f");
  row("final heading error (rad)", v.final_heading_error_rad, "%.4f");
  row("minimum clearance (m)", v.min_clearance_m, "%.3f");
  row("steps in contact", v.contacts, "%.0f");
  row("max cross-track error (m)", v.max_cross_track_m, "%.3f");
  row("duration (s)", v.duration_s, "%.2f");
  row("gear changes", v.gear_changes, "%.0f");
  row("distance driven (m)", v.distance_driven_m, "%.2f");
  html << "</table>\n<h2>Run</h2>\n<video src=\"run.mp4\" controls muted></video>\n"
       << "<h2>Scenario</h2>\n<img src=\"scenario.png\" alt=\"scenario\">\n"
       << "<h2>Plan: tree, path before (orange) and after optimisation</h2>\n<img src=\"plan.png\" alt=\"plan\">\n"
       << "<h2>Final frame</h2>\n<img src=\"final.png\" alt=\"final frame\">\n</body></html>\n";
  if (!html) throw core::InputError((fs::path(dir) / "index.html").string(), "", "cannot be written");
}

}  // namespace parkstack::app
