// `parkstack render FILE --plan plan.json [--trace trace.csv] --png FILE.png`.
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "flag_checks.hpp"
#include "help_text.hpp"
#include "parkstack/render/gl_context.hpp"
#include "parkstack/render/scene.hpp"
#include "parkstack/scenarios/load.hpp"
#include "parkstack/stack/files.hpp"

namespace parkstack::app {

Action add_render(CLI::App& app) {
  struct Options {
    std::string file, plan, trace, png, backend = "osmesa", view = "manoeuvre";
    int width = 1280, height = 720;
    bool grid = false;
  };
  auto o = std::make_shared<Options>();
  const Options d;
  app.add_option("file", o->file, "Scenario file")->required();
  app.add_option("--plan", o->plan, "plan.json from `plan -o` or `run --out` (use `plan --tree` to see the tree), or a CSV plan");
  app.add_option("--trace", o->trace, "trace.csv from `run --out`: draws the executed trace and the car at its end");
  app.add_option("--png", o->png, "Output PNG")->required()->check(extension_check(".png"))->group(kOutputsGroup);
  app.add_option("--backend", o->backend, with_default("Off-screen GL: osmesa | egl", "", d.backend))
      ->check(name_check({"osmesa", "egl"}))->group(kOutputsGroup);
  app.add_option("--width", o->width, with_default("Image width", "px", std::to_string(d.width)))->check(CLI::Range(16, 7680))->group(kOutputsGroup);
  app.add_option("--height", o->height, with_default("Image height", "px", std::to_string(d.height)))->check(CLI::Range(16, 4320))->group(kOutputsGroup);
  app.add_option("--view", o->view,
                 with_default("What the camera frames: manoeuvre (the path, the slot, the obstacles near them) | scene (the whole bounds)",
                              "", d.view))
      ->check(name_check({"manoeuvre", "scene"}))->group(kOutputsGroup);
  app.add_flag("--grid", o->grid, with_default("Draw a metric grid with coordinates", "", "off"))->group(kOutputsGroup);
  return [o] {
    const core::Scenario s = scenarios::load(o->file);
    render::SceneLayers layers;
    layers.title = s.name;
    layers.grid = o->grid;
    if (o->view == "scene") layers.frame = s.bounds;
    if (!o->plan.empty()) {
      const stack::PlanFile plan = stack::read_plan(o->plan, s, /*allow_no_path=*/true);  // a failed plan's tree
      layers.path = plan.path;
      layers.path_before_opt = plan.path_before_opt;
      layers.tree = plan.tree;
    }
    if (!o->trace.empty()) {
      const core::Trace trace = stack::read_trace_csv(o->trace, s);
      for (const auto& r : trace.rows) layers.trace.push_back(r.pose);
      if (!trace.rows.empty()) {
        layers.car = trace.rows.back().pose;
        layers.steer_rad = trace.rows.back().steer;
      }
    } else {
      layers.car = s.init;
    }
    const auto gl = render::create_context(*render::parse_backend(o->backend));
    render::write_png(render::render_scene(*gl, s, layers, o->width, o->height), o->png);
    std::cout << o->png << ": " << o->width << "x" << o->height << " (" << gl->renderer() << ")\n";
    return exit_code::ok;
  };
}

}  // namespace parkstack::app
