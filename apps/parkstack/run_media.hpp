#pragma once
// The pictures of a run: the video and the HTML report.
#include <string>

#include <CLI/CLI.hpp>

#include "parkstack/render/gl_context.hpp"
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

/// Renders the run frame by frame into an MP4; returns the number of frames. Needs a driven run.
int write_video(const RunPictures& run, const std::string& file, const MediaOptions& o);

/// index.html with the scenario, the plan (or the tree grown and why no path
/// was found), the final frame, the video and the metrics.
void write_report(const RunPictures& run, const std::string& dir, const MediaOptions& o);

}  // namespace parkstack::app
