#include "parkstack/render/scene.hpp"

#include <cmath>
#include <cstdio>

#include "parkstack/render/shapes.hpp"
#include "parkstack/render/text.hpp"

namespace parkstack::render {

namespace {

using V = Eigen::Vector2d;

std::vector<V> positions(const std::vector<core::Pose>& poses) {
  std::vector<V> out;
  for (const auto& p : poses) out.push_back(p.position());
  return out;
}

// Widths are given in pixels and turned into metres, so they look the same at any zoom.
struct Pen {
  const Camera& cam;
  double m(double px) const { return px / cam.pixels_per_metre(); }
};

using Batches = std::vector<std::pair<Triangles, Rgba>>;

void add_path(Batches& out, const core::Path& path, double width_m) {
  // One polyline per single-direction stretch, coloured by direction; cusps as dots.
  Triangles dots;
  std::vector<V> run;
  auto flush = [&](core::Direction d) {
    Triangles t;
    add_polyline(t, run, width_m);
    out.push_back({std::move(t), d == core::Direction::forward ? colours::forward : colours::reverse});
    run.clear();
  };
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    if (i > 0 && path.points[i].direction != path.points[i - 1].direction) {
      flush(path.points[i - 1].direction);
      add_disc(dots, path.points[i].pose.position(), 2.0 * width_m);
    }
    run.push_back(path.points[i].pose.position());
  }
  if (!path.points.empty()) flush(path.points.back().direction);
  out.push_back({std::move(dots), colours::cusp});
}

void draw_car(Canvas& canvas, const Camera& cam, const core::CarParams& car, const core::Pose& pose, double steer) {
  const core::CarParams body = core::without_margin(car);
  const auto corners = core::footprint_corners(body, pose);
  Triangles fill, outline, wheels, heading;
  add_polygon(fill, {corners.begin(), corners.end()});
  canvas.triangles(cam, fill, colours::car);
  const Pen pen{cam};
  add_outline(outline, {corners.begin(), corners.end()}, pen.m(2.0));
  canvas.triangles(cam, outline, {0.05f, 0.05f, 0.1f, 1.0f});
  const V fwd(std::cos(pose.heading), std::sin(pose.heading)), left(-fwd.y(), fwd.x());
  const double half_track = 0.5 * car.width - 0.25, wheel = 0.35;
  auto add_wheel = [&](const V& centre, double angle) {
    const V d(std::cos(angle), std::sin(angle));
    add_polyline(wheels, {centre - wheel * d, centre + wheel * d}, 0.22);
  };
  const V rear = pose.position(), front = rear + car.wheelbase * fwd;
  for (double side : {-1.0, 1.0}) {
    add_wheel(rear + side * half_track * left, pose.heading);
    add_wheel(front + side * half_track * left, pose.heading + steer);
  }
  canvas.triangles(cam, wheels, {0.05f, 0.05f, 0.05f, 1.0f});
  add_polyline(heading, {rear, front + 0.6 * fwd}, pen.m(3.0));  // which way it faces
  canvas.triangles(cam, heading, {1.0f, 1.0f, 1.0f, 0.9f});
}

// A round number of metres that spans about 150 px.
double scale_bar_metres(double px_per_m) {
  const double want = 150.0 / px_per_m;
  double best = 1.0;
  for (double base = 0.01; base < 1e5; base *= 10.0)
    for (double k : {1.0, 2.0, 5.0})
      if (k * base <= want) best = k * base;
  return best;
}

}  // namespace

struct SceneRenderer::Impl {
  Impl(GlContext& context, const core::Scenario& scenario, int w, int h)
      : s(scenario), cam(scenario.bounds, w, h), canvas(context, w, h), width(w), height(h) {}
  const core::Scenario& s;
  Camera cam;
  Canvas canvas;
  int width, height;
  Batches fixed;  // drawn in every frame: the scenario and the plan
  TextRenderer text{16}, big{28};
};

SceneRenderer::SceneRenderer(GlContext& context, const core::Scenario& s, const SceneLayers& plan, int width, int height)
    : impl_(std::make_unique<Impl>(context, s, width, height)) {
  const Pen pen{impl_->cam};
  Batches& b = impl_->fixed;
  Triangles bounds;
  add_outline(bounds, {{s.bounds.x_min, s.bounds.y_min}, {s.bounds.x_max, s.bounds.y_min},
                       {s.bounds.x_max, s.bounds.y_max}, {s.bounds.x_min, s.bounds.y_max}}, pen.m(1.0));
  b.push_back({std::move(bounds), {0.6f, 0.6f, 0.6f, 1.0f}});

  Triangles obstacles;
  for (const auto& c : s.obstacles.circles) add_disc(obstacles, c.center, c.radius, 48);
  for (const auto& g : s.obstacles.segments) add_polyline(obstacles, {g.a, g.b}, std::max(pen.m(3.0), 0.05));
  for (const auto& p : s.obstacles.polygons) add_polygon(obstacles, p.points);
  b.push_back({std::move(obstacles), colours::obstacle});

  const core::CarParams body = core::without_margin(s.car);
  for (const bool is_goal : {false, true}) {
    const core::Pose& target = is_goal ? s.goal : s.init;
    const auto corners = core::footprint_corners(body, target);
    Triangles outline;
    add_outline(outline, {corners.begin(), corners.end()}, pen.m(2.0));
    add_polyline(outline, {target.position(), target.position() + 1.0 * V(std::cos(target.heading), std::sin(target.heading))}, pen.m(2.0));
    b.push_back({std::move(outline), is_goal ? colours::goal : Rgba{0.4f, 0.4f, 0.4f, 1.0f}});
  }

  Triangles tree;
  for (const auto& edge : plan.tree) add_polyline(tree, positions(edge), pen.m(1.0), false);
  b.push_back({std::move(tree), colours::tree});

  std::vector<core::Pose> before;
  for (const auto& p : plan.path_before_opt.points) before.push_back(p.pose);
  Triangles orange;
  add_polyline(orange, positions(before), pen.m(2.5));
  b.push_back({std::move(orange), colours::before_opt});
  add_path(b, plan.path, pen.m(3.0));
}

SceneRenderer::~SceneRenderer() = default;

Image render_scene(GlContext& context, const core::Scenario& s, const SceneLayers& L, int width, int height) {
  return SceneRenderer(context, s, L, width, height).render(L);
}

Image SceneRenderer::render(const SceneLayers& L) {
  const core::Scenario& s = impl_->s;
  const Camera& cam = impl_->cam;
  Canvas& canvas = impl_->canvas;
  const int width = impl_->width, height = impl_->height;
  const Pen pen{cam};
  canvas.clear(colours::background);
  for (const auto& [triangles, colour] : impl_->fixed) canvas.triangles(cam, triangles, colour);

  // The trace has a pose per 10 ms step: a point every 2 px is plenty.
  std::vector<V> driven;
  for (const auto& p : L.trace)
    if (driven.empty() || (p.position() - driven.back()).norm() >= pen.m(2.0)) driven.push_back(p.position());
  if (!L.trace.empty()) driven.push_back(L.trace.back().position());
  Triangles trace;
  add_polyline(trace, driven, pen.m(2.0));
  canvas.triangles(cam, trace, colours::trace);

  if (L.car) draw_car(canvas, cam, s.car, *L.car, L.steer_rad);
  if (L.lookahead) {
    Triangles dot;
    add_disc(dot, *L.lookahead, pen.m(5.0));
    canvas.triangles(cam, dot, colours::lookahead);
  }

  // The scale bar, bottom left.
  const double bar_m = scale_bar_metres(cam.pixels_per_metre());
  const double bar_px = bar_m * cam.pixels_per_metre();
  Image image = [&] {
    // Drawn in pixel space: a camera over the image itself, one unit per pixel, y up.
    const Camera px(core::Bounds{0, static_cast<double>(width), 0, static_cast<double>(height)}, width, height, 0.0);
    Triangles bar;
    add_polyline(bar, {{20.0, 20.0}, {20.0 + bar_px, 20.0}}, 4.0);
    add_polyline(bar, {{20.0, 14.0}, {20.0, 26.0}}, 2.0);
    add_polyline(bar, {{20.0 + bar_px, 14.0}, {20.0 + bar_px, 26.0}}, 2.0);
    canvas.triangles(px, bar, {0.1f, 0.1f, 0.1f, 1.0f});
    return canvas.read();
  }();

  const TextRenderer& text = impl_->text;
  const TextRenderer& big = impl_->big;
  char label[64];
  std::snprintf(label, sizeof label, bar_m >= 1.0 ? "%.0f m" : "%.2f m", bar_m);
  text.draw(image, 20 + static_cast<int>(bar_px) + 8, height - 14, label, {0.1f, 0.1f, 0.1f, 1.0f});

  // The legend, top right.
  const std::pair<const char*, Rgba> legend[] = {{"obstacle", colours::obstacle},   {"goal", colours::goal},
                                                 {"tree", colours::tree},           {"path before optimisation", colours::before_opt},
                                                 {"path, forward", colours::forward}, {"path, reverse", colours::reverse},
                                                 {"cusp", colours::cusp},           {"executed trace", colours::trace}};
  int y = 24;
  for (const auto& [name, colour] : legend) {
    const int x = width - 230;
    image.fill_rect(x, y - 8, x + 22, y - 1, {colour.r, colour.g, colour.b, 1.0f});
    text.draw(image, x + 30, y, name, {0.1f, 0.1f, 0.1f, 1.0f});
    y += text.line_height();
  }

  // The HUD, top left, and the verdict banner.
  y = 24;
  if (!L.title.empty()) {
    text.draw(image, 16, y, L.title, {0.1f, 0.1f, 0.1f, 1.0f});
    y += text.line_height();
  }
  for (const auto& line : L.hud) {
    text.draw(image, 16, y, line, {0.1f, 0.1f, 0.1f, 1.0f});
    y += text.line_height();
  }
  if (L.verdict) {
    const std::string banner = *L.verdict ? "PASS" : "FAIL";
    big.draw(image, width / 2 - big.width(banner) / 2, 40, banner,
             *L.verdict ? Rgba{0.0f, 0.6f, 0.2f, 1.0f} : Rgba{0.85f, 0.0f, 0.0f, 1.0f});
  }
  return image;
}

}  // namespace parkstack::render
