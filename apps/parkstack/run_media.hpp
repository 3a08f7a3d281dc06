#pragma once
// The pictures of a run: the video and the HTML report.
#include <string>

#include <CLI/CLI.hpp>

#include "parkstack/render/gl_context.hpp"
#include "parkstack/render/scene.hpp"
#include "parkstack/stack/files.hpp"
#include "parkstack/stack/run.hpp"

namespace parkstack::app {

struct MediaFlags {
  std::string backend = "osmesa";
  int width = 1280, height = 720;
  double fps = 30.0;
  double playback_speed = 2.0;  // simulated seconds per video second
  bool grid = false;
};
void add_media_flags(CLI::App& app, MediaFlags& flags);

struct MediaOptions {
  render::Backend backend = render::Backend::osmesa;
  int width = 1280, height = 720;
  double fps = 30.0;
  double playback_speed = 2.0;
  bool grid = false;  // a metric grid in every picture
};
/// Throws core::InputError for an odd frame size (yuv420p needs even sides).
MediaOptions to_media_options(const MediaFlags& flags);

/// What a picture of a run draws from.
struct RunPictures {
  const core::Scenario& scenario;
  const stack::RunResult& result;
  const stack::PlanFile& external;  // the plan executed when it came from a file
};

/// The layers every picture of the run shares: the tree and the paths, from the planner or the plan file.
render::SceneLayers plan_layers(const RunPictures& run, const MediaOptions& o);
/// What trace row k adds: the trace so far, the car, the lookahead, the HUD (with the
/// playback speed when > 0) and, on the last frame, the verdict.
render::SceneLayers frame_layers(const RunPictures& run, std::size_t k, bool last, double playback_speed);

/// Renders the run frame by frame into an MP4; returns the number of frames. Needs a driven run.
int write_video(const RunPictures& run, const std::string& file, const MediaOptions& o);

}  // namespace parkstack::app
