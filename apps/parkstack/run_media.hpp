#pragma once
// The pictures of a run: the video and the HTML report.
#include <string>

#include "parkstack/planner/plan.hpp"
#include "parkstack/render/gl_context.hpp"
#include "parkstack/sim/closed_loop.hpp"

namespace parkstack::app {

struct MediaOptions {
  render::Backend backend = render::Backend::osmesa;
  int width = 1280, height = 720;
  double fps = 30.0;
  double playback_speed = 2.0;  // simulated seconds per video second
};

/// Renders the run frame by frame into an MP4; returns the number of frames.
int write_video(const core::Scenario& s, const planner::PlanResult& plan, const sim::RunResult& run,
                const std::string& file, const MediaOptions& o);

/// index.html with the scenario, the plan, the final frame, the video and the metrics.
void write_report(const core::Scenario& s, const planner::PlanResult& plan, const sim::RunResult& run,
                  const std::string& dir, const MediaOptions& o);

}  // namespace parkstack::app
