#pragma once
// The flags of a run's pictures (--backend, --width, ...), made into report::MediaOptions.
#include <string>

#include <CLI/CLI.hpp>

#include "parkstack/report/run_pictures.hpp"

namespace parkstack::app {

struct MediaFlags {
  std::string backend = "osmesa";
  int width = 1280, height = 720;
  double fps = 30.0;
  double playback_speed = 2.0;  // simulated seconds per video second
  bool grid = false;
};
void add_media_flags(CLI::App& app, MediaFlags& flags);

/// Throws core::InputError for an odd frame size (yuv420p needs even sides).
report::MediaOptions to_media_options(const MediaFlags& flags);

}  // namespace parkstack::app
