#include "parkstack/report/run_pictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "parkstack/core/error.hpp"
#include "parkstack/core/number_text.hpp"
#include "parkstack/render/scene.hpp"
#include "parkstack/render/video.hpp"

namespace parkstack::report {

void check_media_options(const MediaOptions& o, const std::string& where, std::string (*field)(const std::string& name)) {
  auto in = [&](const std::string& name, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi))
      throw core::InputError(where, field(name), "must be from " + core::exact_text(lo) + " to " + core::exact_text(hi) + ", got " + core::exact_text(v));
  };
  in("width", o.width, 16, 3840);
  in("height", o.height, 16, 2160);
  in("fps", o.fps, 1.0, 120.0);
  in("playback_speed", o.playback_speed, 0.1, 100.0);
  if (o.width % 2 || o.height % 2)
    throw core::InputError(where, field("width") + "/" + field("height"),
                           "yuv420p video needs an even width and height, got " + std::to_string(o.width) + "x" + std::to_string(o.height));
}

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
  if (k < ex.agent_rows.size()) {
    for (std::size_t i = 0; i < ex.agent_rows[k].size(); ++i) {
      render::SceneLayers::Agent a;
      const sim::AgentSample& now = ex.agent_rows[k][i];
      if (now.present) a.outline = core::agent_outline(run.scenario.agents[i], now.pose);
      for (std::size_t j = 0; j <= k; ++j)  // its way so far, a point every 10 cm
        if (ex.agent_rows[j][i].present &&
            (a.trail.empty() || (ex.agent_rows[j][i].pose.position() - a.trail.back()).norm() >= 0.1))
          a.trail.push_back(ex.agent_rows[j][i].pose.position());
      L.agents.push_back(std::move(a));
    }
    L.seen = ex.sensing[k].points;
  }
  // The sensors' latest firing at or before row k (recorded with `run --show-sensors`).
  const auto firing = std::upper_bound(ex.beams.begin(), ex.beams.end(), k,
                                       [](std::size_t at, const sim::BeamFiring& f) { return at < f.row; });
  if (firing != ex.beams.begin())
    for (const sim::CastRay& ray : std::prev(firing)->rays) {
      L.beams.emplace_back(ray.from, ray.to);
      if (ray.hit) L.hits.push_back(ray.to);
    }
  auto item = [](const char* fmt, auto... v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v...);
    return std::string(buf);
  };
  L.hud = {item("t %.2f s", row.t), item("speed %+.2f m/s", row.speed), item("gear %s", row.gear > 0 ? "D" : "R"),
           item("steer %+.3f rad", row.steer), item("clearance %.3f m", row.clearance)};
  if (row.replans > 0) L.hud.push_back(item("replans %d", row.replans));
  if (k < ex.sensing.size() && ex.sensing[k].held) L.hud.push_back("held for what the sensors see");
  if (playback_speed > 0) L.hud.push_back(item("video at %gx speed", playback_speed));
  if (last) L.verdict = run.result.pass;
  return L;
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

}  // namespace parkstack::report
