#include "media_flags.hpp"

#include "flag_checks.hpp"
#include "help_text.hpp"
#include "parkstack/core/error.hpp"

namespace parkstack::app {

void add_media_flags(CLI::App& app, MediaFlags& m) {
  const MediaFlags d;
  app.add_option("--backend", m.backend, with_default("Off-screen GL", "", d.backend))->check(name_check({"osmesa", "egl"}))->group(kOutputsGroup);
  app.add_option("--fps", m.fps, with_default("Video frame rate", "1/s", default_number(d.fps)))->check(CLI::Range(1.0, 120.0))->group(kOutputsGroup);
  app.add_option("--playback-speed", m.playback_speed, with_default("Simulated seconds per video second", "", default_number(d.playback_speed)))
      ->check(CLI::Range(0.1, 100.0))->group(kOutputsGroup);
  app.add_option("--width", m.width, with_default("Frame width, even", "px", std::to_string(d.width)))->check(CLI::Range(16, 3840))->group(kOutputsGroup);
  app.add_option("--height", m.height, with_default("Frame height, even", "px", std::to_string(d.height)))->check(CLI::Range(16, 2160))->group(kOutputsGroup);
  app.add_flag("--grid", m.grid, with_default("Draw a metric grid with coordinates", "", "off"))->group(kOutputsGroup);
}

report::MediaOptions to_media_options(const MediaFlags& f) {
  const report::MediaOptions o{*render::parse_backend(f.backend), f.width, f.height, f.fps, f.playback_speed, f.grid};
  report::check_media_options(o, "command line", [](const std::string& name) {
    std::string flag = "--" + name;
    for (char& c : flag)
      if (c == '_') c = '-';
    return flag;
  });
  return o;
}

}  // namespace parkstack::app
