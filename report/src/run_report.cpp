#include "parkstack/report/run_report.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "parkstack/core/error.hpp"
#include "parkstack/render/framing.hpp"
#include "parkstack/render/scene.hpp"
#include "parkstack/stack/files.hpp"
#include "parkstack/report/scripts.hpp"

namespace parkstack::report {

namespace {

namespace fs = std::filesystem;

const char* const kPlots[][2] = {{"speed.png", "Speed and gear"},
                                 {"steering.png", "Steering angle and command"},
                                 {"tracking_error.png", "Cross-track and heading error"},
                                 {"clearance.png", "Clearance to the nearest obstacle"}};

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s)
    out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : c == '"' ? "&quot;" : std::string(1, c);
  return out;
}

std::string cell(const std::optional<double>& v, const char* fmt) {
  if (!v) return "&mdash;";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, *v);
  return buf;
}

std::string figure(const std::string& src, const std::string& caption) {
  return "<figure><img src=\"" + src + "\" alt=\"" + html_escape(caption) + "\"><figcaption>" + html_escape(caption) +
         "</figcaption></figure>\n";
}

// The trace row where the run first touched an obstacle.
std::optional<std::size_t> contact_row(const sim::RunResult& ex) {
  for (std::size_t k = 0; k < ex.trace.rows.size(); ++k)
    if (ex.trace.rows[k].contact) return k;
  return std::nullopt;
}

// The scenario, plan, final and contact pictures; true when there is a contact picture.
bool render_pictures(const RunPictures& run, const std::string& dir, const MediaOptions& o) {
  const core::Scenario& s = run.scenario;
  const stack::RunResult& r = run.result;
  auto gl = render::create_context(o.backend);
  render::SceneLayers scene;
  scene.title = s.name;
  scene.grid = o.grid;
  scene.car = s.init;
  for (const auto& a : s.agents) scene.agents.push_back({core::agent_outline(a, core::agent_state(a, -1.0).pose), {}});
  render::write_png(render::render_scene(*gl, s, scene, o.width, o.height), (fs::path(dir) / "scenario.png").string());

  render::SceneLayers plan = plan_layers(run, o);
  if (!r.driven()) {  // the tree that was grown, over the whole scene, and why nothing was driven
    plan.verdict = false;
    plan.hud = {r.reasons.empty() ? "not driven" : r.reasons.front()};
    plan.car = s.init;
    plan.frame = s.bounds;
  }
  render::write_png(render::render_scene(*gl, s, plan, o.width, o.height), (fs::path(dir) / "plan.png").string());
  if (!r.driven()) return false;

  const sim::RunResult& ex = *r.execution;
  render::SceneRenderer final_frame(*gl, s, plan_layers(run, o), o.width, o.height);
  render::write_png(final_frame.render(frame_layers(run, ex.trace.rows.size() - 1, true, 0.0)),
                    (fs::path(dir) / "final.png").string());
  if (const auto k = contact_row(ex)) {  // the point of contact, zoomed
    render::SceneLayers zoomed = plan_layers(run, o);
    const auto corners = core::footprint_corners(core::without_margin(s.car), ex.trace.rows[*k].pose);
    zoomed.frame = render::bounds_of({corners.begin(), corners.end()}, 1.5);
    render::SceneLayers at_contact = frame_layers(run, *k, true, 0.0);
    const std::string& what = ex.verdict.contact_obstacle;
    std::string touched = what.empty() ? std::string("an obstacle") : what;
    for (const auto& a : ex.verdict.agents)
      if (a.contact) touched = "agent \"" + a.name + "\"";
    at_contact.hud.insert(at_contact.hud.begin(), "contact with " + touched);
    render::SceneRenderer contact(*gl, s, zoomed, o.width, o.height);
    render::write_png(contact.render(at_contact), (fs::path(dir) / "contact.png").string());
    return true;
  }
  return false;
}

void metrics_table(std::ostream& html, const stack::RunResult& r) {
  const sim::Verdict* v = r.driven() ? &r.execution->verdict : nullptr;
  auto metric = [&](auto member) { return v ? std::optional<double>(static_cast<double>(v->*member)) : std::nullopt; };
  auto row = [&](const char* name, const std::string& value) {
    html << "<tr><th scope=\"row\">" << name << "</th><td>" << value << "</td></tr>\n";
  };
  html << "<h2 id=\"metrics\">Metrics</h2>\n<table>\n";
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
  row("replans", cell(metric(&sim::Verdict::replans), "%.0f"));
  row("distance driven (m)", cell(metric(&sim::Verdict::distance_driven_m), "%.2f"));
  html << "</table>\n";
  if (!v) return;
  // How it drove (sim/manoeuvre.hpp's table): TPCAP's score and what a driver minds.
  html << "<h3 id=\"manoeuvre\">Manoeuvre</h3>\n<table>\n";
  for (const sim::ManoeuvreMetric& m : sim::manoeuvre_metric_table()) {
    html << "<tr><th scope=\"row\"><code>" << m.key << "</code></th><td>" << cell(m.get(v->manoeuvre), "%.3f") << " " << m.unit
         << "</td><td>" << html_escape(m.doc) << "</td></tr>\n";
  }
  html << "</table>\n";
  if (v->agents.empty()) return;
  // The moving world: each agent, and how the safety layer held the car.
  html << "<h3 id=\"agents\">Agents</h3>\n<p>The safety layer held the car " << v->safety_stops << " time"
       << (v->safety_stops == 1 ? "" : "s") << ", " << cell(v->held_s, "%.1f") << " s in all, and asked for "
       << v->agent_replans << " new path" << (v->agent_replans == 1 ? "" : "s") << " around what stood in its way.</p>\n<table>\n"
       << "<tr><th>agent</th><th>started (s)</th><th>least distance (m)</th><th>least time to collision (s)</th><th>touched</th></tr>\n";
  for (const sim::AgentOutcome& a : v->agents)
    html << "<tr><td>" << html_escape(a.name) << "</td><td>" << (a.start_s ? cell(*a.start_s, "%.2f") : "never")
         << "</td><td>" << (std::isfinite(a.min_distance_m) ? cell(a.min_distance_m, "%.3f") : "never present") << "</td><td>"
         << (a.min_time_to_collision_s ? cell(*a.min_time_to_collision_s, "%.2f") : "never closing") << "</td><td>"
         << (a.contact ? "<span class=\"fail\">yes</span>" + (a.contact_speed_mps ? cell(*a.contact_speed_mps, ", at %.2f m/s") : "") : "no")
         << "</td></tr>\n";
  html << "</table>\n";
}

void provenance_table(std::ostream& html, const ReportContext& c, const core::Scenario& s) {
  const stack::Provenance& p = c.provenance;
  auto row = [&](const char* name, const std::string& value, bool code = false) {
    html << "<tr><th scope=\"row\">" << name << "</th><td>" << (code ? "<code>" : "") << html_escape(value)
         << (code ? "</code>" : "") << "</td></tr>\n";
  };
  html << "<h2 id=\"provenance\">Provenance</h2>\n<table>\n";
  if (!p.command_line.empty()) row("command line", p.command_line, true);
  row("parkstack", p.parkstack_version + " (commit " + p.git_commit + ")");
  row("seed", std::to_string(c.config.seed));
  row("planner", planner::to_string(c.config.planner.planner));
  row("scenario", p.scenario.path + " (sha256 " + p.scenario.sha256 + ")");
  if (!p.plan.path.empty()) row("plan executed", p.plan.path + " (sha256 " + p.plan.sha256 + ")");
  row("host", p.host + ", " + p.cpu_model);
  row("started (UTC)", p.started_utc);
  html << "</table>\n<details><summary>Every setting of the run (plan.json's and verdict.json's <code>config</code>)</summary>"
          "<pre>" << html_escape(nlohmann::ordered_json::parse(stack::config_json_text(c.config, s)).dump(2)) << "</pre></details>\n";
}

}  // namespace

RunFiles run_files(const stack::RunResult& result, const stack::RunConfig& config, const core::Scenario& scenario,
                   const stack::Provenance& provenance) {
  RunFiles files;
  if (result.plan) files.plan_json = stack::plan_json(*result.plan, config, scenario, provenance);
  if (result.driven()) files.trace_csv = stack::trace_csv(result.execution->trace, scenario);
  if (result.driven()) files.agents_csv = stack::agents_csv(*result.execution, scenario);
  files.verdict_json = stack::verdict_json(result, config, scenario, provenance);
  return files;
}

void write_run_files(const RunFiles& files, const std::string& dir) {
  if (!files.plan_json.empty()) stack::write_text(fs::path(dir) / "plan.json", files.plan_json);
  if (!files.trace_csv.empty()) stack::write_text(fs::path(dir) / "trace.csv", files.trace_csv);
  if (!files.agents_csv.empty()) stack::write_text(fs::path(dir) / "agents.csv", files.agents_csv);
  if (!files.verdict_json.empty()) stack::write_text(fs::path(dir) / "verdict.json", files.verdict_json);
}

void write_report(const RunPictures& run, const ReportContext& context, const std::string& dir, const MediaOptions& o) {
  stack::make_dir(dir);
  const core::Scenario& s = run.scenario;
  const stack::RunResult& r = run.result;
  write_run_files(context.files, dir);
  const bool contact_picture = render_pictures(run, dir, o);
  if (r.driven()) {
    write_video(run, (fs::path(dir) / "run.mp4").string(), o);
    run_script(shipped_script("trace_plots.py", PARKSTACK_TRACE_PLOTS_SCRIPT),
               {(fs::path(dir) / "trace.csv").string(), (fs::path(dir) / "plots").string()}, "report plots");
  }

  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       << "<title>parkstack: " << html_escape(s.name) << (r.pass ? " (PASS)" : " (FAIL)") << "</title>\n"
       << "<style>body{font-family:sans-serif;max-width:1320px;margin:auto;padding:0 12px;color:#191919}"
          "img,video{max-width:100%;height:auto}figure{margin:12px 0}figcaption{color:#555;font-size:90%}"
          "table{border-collapse:collapse}th,td{padding:2px 12px;border-bottom:1px solid #ddd;text-align:left}"
          "th{font-weight:normal;color:#444}.pass{color:#007a55}.fail{color:#c00}.plots{display:flex;flex-wrap:wrap;gap:8px}"
          ".plots figure{flex:1 1 600px}pre{white-space:pre-wrap;font-size:85%}</style>\n</head>\n<body>\n"
       << "<h1>" << html_escape(s.name) << ": <span class=\"" << (r.pass ? "pass\">PASS" : "fail\">FAIL") << "</span></h1>\n";
  if (!r.reasons.empty()) {
    html << "<h2 id=\"why\">Why it failed</h2>\n<ul>\n";
    for (const auto& reason : r.reasons) html << "<li>" << html_escape(reason) << "</li>\n";
    html << "</ul>\n";
    if (contact_picture) html << figure("contact.png", "The point of contact, zoomed");
    if (!r.driven()) html << figure("plan.png", "The tree the planner grew, and why nothing was driven");
  } else {
    html << "<p>Planned, checked and driven to the goal without touching anything.</p>\n";
  }
  if (r.driven()) {
    char caption[128];
    std::snprintf(caption, sizeof caption, "The run, played at %gx (%g simulated seconds per second of video)",
                  o.playback_speed, o.playback_speed);
    html << "<h2 id=\"run\">Run</h2>\n<figure><video src=\"run.mp4\" controls preload=\"metadata\" width=\""
         << o.width << "\" height=\"" << o.height << "\"></video><figcaption>" << caption << "</figcaption></figure>\n";
  }
  html << "<h2 id=\"pictures\">Pictures</h2>\n" << figure("scenario.png", "The scenario: start, goal and obstacles");
  if (r.driven()) html << figure("plan.png", "The plan: the tree grown, the path before and after optimisation");
  if (r.driven()) html << figure("final.png", "The final frame: the driven trace over the plan");
  if (r.driven()) {
    html << "<h2 id=\"plots\">Over time</h2>\n<p>Cusps (gear changes) dotted, replans dashed.</p>\n<div class=\"plots\">\n";
    for (const auto& [file, caption] : kPlots) html << figure(std::string("plots/") + file, caption);
    html << "</div>\n";
  }
  metrics_table(html, r);
  provenance_table(html, context, s);
  html << "<h2 id=\"files\">Files</h2>\n<ul>\n";
  for (const auto& [file, text, what] : {std::tuple{"plan.json", &context.files.plan_json, "the plan, its tree and settings"},
                                         {"trace.csv", &context.files.trace_csv, "every simulation step"},
                                         {"agents.csv", &context.files.agents_csv, "every agent at every step"},
                                         {"verdict.json", &context.files.verdict_json, "the verdict and the metrics"}})
    if (!text->empty()) html << "<li><a href=\"" << file << "\">" << file << "</a>: " << what << "</li>\n";
  html << "</ul>\n</body>\n</html>\n";
  stack::write_text(fs::path(dir) / "index.html", html.str());
}

}  // namespace parkstack::report
