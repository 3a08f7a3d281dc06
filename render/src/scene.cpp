#include "parkstack/render/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "overlay_draw.hpp"
#include "parkstack/render/framing.hpp"
#include "parkstack/render/text.hpp"
#include "world_layers.hpp"

namespace parkstack::render {

namespace {

using V = Eigen::Vector2d;

constexpr double kInsetMinWidthPx = 480, kInsetMinHeightPx = 270;  // below this, insets would hide the scene
constexpr double kCuspsMergePx = 8.0;         // closer cusps get a zoomed inset (times the UI scale)
constexpr double kZoomMarginMetres = 0.6;     // around the crowded cusps
constexpr double kMinZoom = 2.5;              // an inset that magnifies less is not worth its corner

FrameContent content_of(const SceneLayers& L) {
  FrameContent c;
  for (const auto& p : L.path.points) c.points.push_back(p.pose.position());
  for (const auto& p : L.path_before_opt.points) c.points.push_back(p.pose.position());
  for (const auto& p : L.trace) c.points.push_back(p.position());
  if (L.car) c.points.push_back(L.car->position());
  return c;
}

SceneLayers without_tree(const SceneLayers& L) {
  SceneLayers out = L;
  out.tree.clear();
  return out;
}

// The cusps lying within `px` pixels of another, with a margin: what a zoom inset shows.
std::optional<core::Bounds> crowded_cusps(const core::Path& path, const Camera& cam, double px) {
  const std::vector<V> cusps = cusps_of(path);
  std::vector<V> crowded;
  for (std::size_t i = 0; i < cusps.size(); ++i)
    for (std::size_t j = 0; j < cusps.size(); ++j)
      if (i != j && (cusps[i] - cusps[j]).norm() * cam.pixels_per_metre() < px) {
        crowded.push_back(cusps[i]);
        break;
      }
  if (crowded.empty()) return std::nullopt;
  return bounds_of(crowded, kZoomMarginMetres);
}

double area(const core::Bounds& b) { return b.width() * b.height(); }

struct Inset {
  explicit Inset(const core::Bounds& w) : world(w) {}
  core::Bounds world;
  Camera cam{core::Bounds{0, 1, 0, 1}, 1, 1, 0.0};  // set when the inset is placed
  Batches fixed;
};

}  // namespace

core::Bounds scene_frame(const core::Scenario& s, const SceneLayers& L) {
  return L.frame ? *L.frame : manoeuvre_frame(s, content_of(L));
}

struct SceneRenderer::Impl {
  Impl(GlContext& context, const core::Scenario& scenario, const SceneLayers& plan, int w, int h)
      : s(scenario),
        width(w),
        height(h),
        ui(ui_scale(w, h)),
        frame(scene_frame(scenario, plan)),
        cam(frame, w, h, 12.0 * ui),
        canvas(context, w, h),
        text(std::max(9, static_cast<int>(std::lround(15 * ui)))),
        big(std::max(11, static_cast<int>(std::lround(26 * ui)))),
        plan_paths(without_tree(plan)),
        has_tree(!plan.tree.empty()),
        grid(plan.grid) {}

  Pen pen(const Camera& c) const { return {ui / c.pixels_per_metre()}; }
  int pad_px() const { return static_cast<int>(std::lround(10 * ui)); }      // from the image's edges
  std::string scale_label() const {
    char label[32];
    std::snprintf(label, sizeof label, bar_m >= 1.0 ? "%.0f m" : "%.2f m", bar_m);
    return label;
  }
  int inner_px() const { return static_cast<int>(std::lround(6 * ui)); }     // inside a backdrop
  core::Bounds visible() const {  // the world the whole image shows (the frame, and more on one axis)
    const V a = cam.to_world({0, height}), b = cam.to_world({width, 0});
    return {a.x(), b.x(), a.y(), b.y()};
  }
  void lay_out(const Image& scene, const SceneLayers& first);
  void place_inset(Inset& inset, std::optional<PixelRect>& slot, const Image& scene,
                   const std::vector<PixelRect>& taken, double share);
  std::vector<PixelRect> candidates(int rw, int rh) const;
  void draw_grid_labels(Image& image) const;

  const core::Scenario s;  // a copy: the renderer may outlive the scenario it was given
  int width, height;
  double ui;
  core::Bounds frame;
  Camera cam;
  Canvas canvas;
  TextRenderer text, big;
  SceneLayers plan_paths;  // the plan without its tree (for the legend and the insets)
  bool has_tree;
  bool grid;
  double grid_step_m = 1.0;
  Batches fixed, grid_lines;
  std::optional<Overlays> layout;
  std::optional<Inset> zoom, overview;
  int hud_lines = 1;
  Image last_frame;  // its storage reused by every frame
  bool background_saved = false;
  double bar_m = 1.0;
};

std::vector<PixelRect> SceneRenderer::Impl::candidates(int rw, int rh) const {
  const int pad = pad_px();
  std::vector<PixelRect> c = corners(width, height, rw, rh, pad);
  // Also just under the title block and just above the scale bar.
  const int below = (layout->banner ? layout->banner->y1 : layout->hud.y1) + pad;
  c.push_back({pad, below, pad + rw, below + rh});
  c.push_back({pad, layout->scale_bar.y0 - pad - rh, pad + rw, layout->scale_bar.y0 - pad});
  return c;
}

void SceneRenderer::Impl::place_inset(Inset& inset, std::optional<PixelRect>& slot, const Image& scene,
                                      const std::vector<PixelRect>& taken, double share) {
  std::optional<PixelRect> rect;
  for (const double shrink : {1.0, 0.8, 0.65}) {  // smaller, where a full-size one finds no free corner
    const int iw = static_cast<int>(std::lround(shrink * share * width));
    const double aspect = inset.world.height() / std::max(inset.world.width(), 1e-9);
    const int ih = static_cast<int>(std::lround(std::clamp(iw * aspect, shrink * 0.2 * height, shrink * 0.42 * height)));
    if ((rect = least_covering(scene, candidates(iw, ih), taken))) break;
  }
  if (!rect) return;
  inset.cam = Camera::in_rect(inset.world, rect->x0, rect->y0, rect->width(), rect->height(), 6.0 * ui);
  inset.fixed = plan_batches(s, plan_paths, pen(inset.cam));
  slot = rect;
}

void SceneRenderer::Impl::lay_out(const Image& scene, const SceneLayers& first) {
  Overlays o;
  o.ui_scale = ui;
  layout = o;
  const int pad = pad_px(), inner = inner_px();
  const int lh = text.line_height();

  // Title and HUD, top left; room for the lines of the first frame (numbers change, their count does not).
  const int max_w = width - 2 * pad - 2 * inner;
  const int max_lines = std::max(1, static_cast<int>(0.25 * height / lh));
  std::vector<std::string> lines = wrap_items(text, first.hud, max_w, max_lines - (first.title.empty() ? 0 : 1));
  if (!first.title.empty()) lines.insert(lines.begin(), fit_text(text, first.title, max_w));
  hud_lines = std::max<int>(1, static_cast<int>(lines.size()));
  int widest = 0;
  for (const auto& l : lines) widest = std::max(widest, text.width(l));
  const int hud_w = std::min(max_w, static_cast<int>(widest * 1.15) + lh);
  layout->hud = {pad, pad, pad + hud_w + 2 * inner, pad + hud_lines * lh + 2 * inner};
  layout->banner = PixelRect{pad, layout->hud.y1 + inner, pad + big.width("FAIL") + 4 * inner,
                             layout->hud.y1 + inner + big.line_height() + inner};

  // Scale bar, bottom left.
  bar_m = round_metres(cam.pixels_per_metre(), 120 * ui);
  const int bar_px = static_cast<int>(std::lround(bar_m * cam.pixels_per_metre()));
  const int bar_w = bar_px + text.width(scale_label()) + static_cast<int>(12 * ui), bar_h = lh + static_cast<int>(6 * ui);
  layout->scale_bar = {pad, height - pad - bar_h, pad + bar_w, height - pad};

  std::vector<PixelRect> taken{{0, 0, std::max(layout->banner->x1, layout->hud.x1), layout->banner->y1},
                               layout->scale_bar};
  // Nothing covers the start, the goal, or what the zoom inset magnifies.
  auto on_screen = [&](const core::Bounds& b) {
    const V a = cam.to_pixel({b.x_min, b.y_max}), c = cam.to_pixel({b.x_max, b.y_min});
    return PixelRect{static_cast<int>(a.x()), static_cast<int>(a.y()), static_cast<int>(c.x()) + 1, static_cast<int>(c.y()) + 1};
  };
  const core::CarParams body = core::without_margin(s.car);
  for (const core::Pose& p : {s.init, s.goal}) {
    const auto fp = core::footprint_corners(body, p);
    taken.push_back(on_screen(bounds_of({fp.begin(), fp.end()}, 0.0)));
  }
  const auto cusps = crowded_cusps(plan_paths.path, cam, kCuspsMergePx * ui);
  if (cusps) taken.push_back(on_screen(*cusps));

  layout->legend_layers = drawn_layers(s, plan_paths, has_tree, first);
  const int legend_w = legend_width(text, inner, layout->legend_layers);
  const int legend_h = static_cast<int>(layout->legend_layers.size()) * lh + 2 * inner;
  if (legend_w * static_cast<double>(legend_h) <= kMaxLegendShare * width * height) {
    layout->legend = least_covering(scene, candidates(legend_w, legend_h), taken);
    if (layout->legend) taken.push_back(*layout->legend);
  }

  if (width < kInsetMinWidthPx || height < kInsetMinHeightPx) return;
  if (cusps) {
    zoom.emplace(*cusps);
    place_inset(*zoom, layout->zoom, scene, taken, 0.28);
    if (layout->zoom && zoom->cam.pixels_per_metre() < kMinZoom * cam.pixels_per_metre()) layout->zoom.reset();
    if (layout->zoom) taken.push_back(*layout->zoom);
    else zoom.reset();
  }
  if (area(frame) < 0.5 * area(s.bounds)) {
    overview.emplace(s.bounds);
    place_inset(*overview, layout->overview, scene, taken, 0.22);
    if (layout->overview) taken.push_back(*layout->overview);
    else overview.reset();
  }
}

void SceneRenderer::Impl::draw_grid_labels(Image& image) const {
  const core::Bounds v = visible();
  char label[32];
  auto clear_of_overlays = [&](const PixelRect& r) {
    for (const auto& o : {std::optional(layout->hud), layout->banner, std::optional(layout->scale_bar), layout->legend,
                          layout->zoom, layout->overview})
      if (o && o->overlaps(r)) return false;
    return r.inside(width, height);
  };
  for (double x = std::ceil(v.x_min / grid_step_m) * grid_step_m; x <= v.x_max; x += grid_step_m) {
    std::snprintf(label, sizeof label, "%g", x);
    const int px = static_cast<int>(cam.to_pixel({x, 0}).x()) + 2, w = text.width(label);
    const PixelRect r{px, height - text.line_height() - 2, px + w, height - 2};
    if (clear_of_overlays(r)) text.draw(image, r.x0, r.y1 - text.line_height() / 4, label, with_alpha(kInk, 0.7f));
  }
  for (double y = std::ceil(v.y_min / grid_step_m) * grid_step_m; y <= v.y_max; y += grid_step_m) {
    std::snprintf(label, sizeof label, "%g", y);
    const int py = static_cast<int>(cam.to_pixel({0, y}).y()) - 2;
    const PixelRect r{2, py - text.line_height(), 2 + text.width(label), py};
    if (clear_of_overlays(r)) text.draw(image, r.x0, r.y1 - text.line_height() / 4, label, with_alpha(kInk, 0.7f));
  }
}

SceneRenderer::SceneRenderer(GlContext& context, const core::Scenario& s, const SceneLayers& plan, int width, int height)
    : impl_(std::make_unique<Impl>(context, s, plan, width, height)) {
  Impl& m = *impl_;
  SceneLayers with_tree = m.plan_paths;
  with_tree.tree = plan.tree;
  m.fixed = plan_batches(s, with_tree, m.pen(m.cam));
  if (m.grid) {
    m.grid_step_m = round_metres(m.cam.pixels_per_metre(), 90 * m.ui);
    m.grid_lines = grid_batches(m.visible(), m.grid_step_m, m.pen(m.cam));
  }
}

SceneRenderer::~SceneRenderer() = default;

const Camera& SceneRenderer::camera() const { return impl_->cam; }

const Overlays& SceneRenderer::overlays() const {
  static const Overlays none;
  return impl_->layout ? *impl_->layout : none;
}

Image render_scene(GlContext& context, const core::Scenario& s, const SceneLayers& L, int width, int height) {
  return SceneRenderer(context, s, L, width, height).render(L);
}

const Image& SceneRenderer::render(const SceneLayers& L) {
  Impl& m = *impl_;
  Canvas& canvas = m.canvas;
  if (m.background_saved) {
    canvas.restore_background();
  } else {  // drawn once per renderer, then copied: a video's frames share it
    canvas.clear(kBackground);
    draw(canvas, m.cam, m.grid_lines);
    draw(canvas, m.cam, m.fixed);
    canvas.save_background();
    m.background_saved = true;
  }
  draw(canvas, m.cam, frame_batches(m.s, L, m.pen(m.cam)));
  if (!m.layout) m.lay_out(canvas.read(), L);  // once: where the overlays cover least

  for (const auto& [slot, is_overview] : {std::pair{&m.zoom, false}, std::pair{&m.overview, true}}) {
    if (!*slot) continue;
    const Inset* inset = &**slot;
    const PixelRect r = is_overview ? *m.layout->overview : *m.layout->zoom;
    canvas.clip(r.x0, r.y0, r.x1, r.y1);
    canvas.clear(kBackground);
    draw(canvas, inset->cam, inset->fixed);
    const Pen pen = m.pen(inset->cam);
    if (!is_overview) {  // the zoom: the trace and the car too
      draw(canvas, inset->cam, frame_batches(m.s, L, pen));
    } else {  // the overview: where the main picture is, and the car
      Triangles box;
      add_outline(box, {{m.frame.x_min, m.frame.y_min}, {m.frame.x_max, m.frame.y_min}, {m.frame.x_max, m.frame.y_max},
                        {m.frame.x_min, m.frame.y_max}}, pen.m(1.5));
      canvas.triangles(inset->cam, box, kInk);
      if (L.car) {
        Triangles dot;
        add_disc(dot, L.car->position(), pen.m(4.0), 16);
        canvas.triangles(inset->cam, dot, colour_of(Layer::car));
      }
    }
    canvas.unclip();
  }
  Image& image = m.last_frame;
  canvas.read_into(image);

  const Overlays& o = *m.layout;
  const int inner = m.inner_px();
  if (m.grid) m.draw_grid_labels(image);
  char zoomed[48];
  std::snprintf(zoomed, sizeof zoomed, "cusps, %.0fx", m.zoom ? m.zoom->cam.pixels_per_metre() / m.cam.pixels_per_metre() : 0.0);
  for (const auto& [rect, caption] : {std::pair<std::optional<PixelRect>, const char*>{o.zoom, zoomed}, {o.overview, "whole scene"}}) {
    if (!rect) continue;
    draw_backdrop(image, *rect, 0.0f);  // its border
    m.text.draw(image, rect->x0 + inner, rect->y1 - inner, caption, with_alpha(kInk, 0.8f));
  }
  std::vector<std::string> lines;
  const int max_w = o.hud.width() - 2 * inner;
  if (!L.title.empty()) lines.push_back(fit_text(m.text, L.title, max_w));
  for (const auto& l : wrap_items(m.text, L.hud, max_w, m.hud_lines - static_cast<int>(lines.size()))) lines.push_back(l);
  if (!lines.empty()) {
    PixelRect used = o.hud;
    used.y1 = used.y0 + static_cast<int>(lines.size()) * m.text.line_height() + 2 * inner;
    draw_backdrop(image, used, 0.82f);
    draw_lines(image, m.text, used, inner, lines);
  }
  if (L.verdict) draw_banner(image, m.big, *o.banner, *L.verdict);
  draw_scale_bar(image, m.text, o.scale_bar, static_cast<int>(std::lround(m.bar_m * m.cam.pixels_per_metre())),
                 m.scale_label(), m.ui);
  if (o.legend) draw_legend(image, m.text, *o.legend, inner, o.legend_layers);
  return image;
}

}  // namespace parkstack::render
