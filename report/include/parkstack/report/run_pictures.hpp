#pragma once
// The pictures of a run: the layers of its scene, frame by frame, and its video.
#include <string>

#include "parkstack/render/gl_context.hpp"
#include "parkstack/render/scene.hpp"
#include "parkstack/stack/files.hpp"
#include "parkstack/stack/run.hpp"

namespace parkstack::report {

/// How pictures and videos are made (the CLI's --backend, --width, ...).
struct MediaOptions {
  render::Backend backend = render::Backend::osmesa;
  int width = 1280, height = 720;
  double fps = 30.0;
  double playback_speed = 2.0;
  bool grid = false;  // a metric grid in every picture
};
/// Throws core::InputError(where, field, ...) for a size or rate the video cannot take: sides of
/// 16-3840 x 16-2160 px, even (yuv420p), 1-120 fps, playback 0.1-100x. `field` names each
/// option as its caller spells it (e.g. "--width" or "width").
void check_media_options(const MediaOptions& o, const std::string& where, std::string (*field)(const std::string& name));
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

}  // namespace parkstack::report
