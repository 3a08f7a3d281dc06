// `parkstack render FILE --plan plan.json [--trace trace.csv] --png FILE.png`.
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "plan_io.hpp"
#include "parkstack/core/error.hpp"
#include "parkstack/render/gl_context.hpp"
#include "parkstack/render/scene.hpp"
#include "parkstack/scenarios/load.hpp"

namespace parkstack::app {

Action add_render(CLI::App& app) {
  struct Options {
    std::string file, plan, trace, png, backend = "osmesa";
    int width = 1280, height = 720;
  };
  auto o = std::make_shared<Options>();
  app.add_option("file", o->file, "Scenario file")->required();
  app.add_option("--plan", o->plan, "plan.json from `plan -o` or `run --out` (use `plan --tree` to see the tree)");
  app.add_option("--trace", o->trace, "trace.csv from `run --out`: draws the executed trace and the car at its end");
  app.add_option("--png", o->png, "Output PNG")->required();
  app.add_option("--backend", o->backend, "Off-screen GL: osmesa | egl")->check(CLI::IsMember({"osmesa", "egl"}));
  app.add_option("--width", o->width, "Image width (px)")->check(CLI::Range(64, 7680));
  app.add_option("--height", o->height, "Image height (px)")->check(CLI::Range(64, 4320));
  return [o] {
    const core::Scenario s = scenarios::load(o->file);
    render::SceneLayers layers;
    layers.title = s.name;
    if (!o->plan.empty()) {
      const PlanFile plan = read_plan_json(o->plan, s);
      layers.path = plan.path;
      layers.path_before_opt = plan.path_before_opt;
      layers.tree = plan.tree;
    }
    if (!o->trace.empty()) {
      const core::Trace trace = read_trace_csv(o->trace, s);
      for (const auto& r : trace.rows) layers.trace.push_back(r.pose);
      if (!trace.rows.empty()) {
        layers.car = trace.rows.back().pose;
        layers.steer_rad = trace.rows.back().steer;
      }
    } else {
      layers.car = s.init;
    }
    std::unique_ptr<render::GlContext> gl;
    try {
      gl = render::create_context(*render::parse_backend(o->backend));
    } catch (const std::exception& e) {
      std::cerr << "parkstack render: " << e.what() << "\n";
      return 1;
    }
    const render::Image image = render::render_scene(*gl, s, layers, o->width, o->height);
    try {
      render::write_png(image, o->png);
    } catch (const std::exception& e) {
      throw core::InputError(o->png, "", e.what());
    }
    std::cout << o->png << ": " << o->width << "x" << o->height << " (" << gl->renderer() << ")\n";
    return 0;
  };
}

}  // namespace parkstack::app
