// What a reader sees at a glance, checked in pixels: the palette's colours stay
// apart (also for colour-blind readers, by an independent CIELAB and Machado
// et al. 2009 simulation), the legend has a backdrop and lists only what is
// drawn, the HUD, banner, legend, scale bar and insets never overlap at
// 1280x720 or 320x180, text grows with the image, and the camera frames the
// manoeuvre with a margin, adding a zoom inset where cusps crowd and an
// overview where the frame shows part of the scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "parkstack/render/framing.hpp"
#include "parkstack/render/gl_context.hpp"
#include "parkstack/render/scene.hpp"
#include "resident_driver.hpp"
#include "test_support.hpp"

using namespace parkstack;
using V = Eigen::Vector2d;

namespace {

// --- an independent colour oracle: sRGB -> CIELAB (D65), and colour-vision-deficiency simulation ---
double linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double gamma(double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055; }

std::array<double, 3> lab(const std::array<double, 3>& srgb) {
  const double r = linear(srgb[0]), g = linear(srgb[1]), b = linear(srgb[2]);
  const double x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047, y = 0.2126 * r + 0.7152 * g + 0.0722 * b,
               z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
  auto f = [](double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116.0; };
  return {116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))};
}

using Matrix = std::array<std::array<double, 3>, 3>;
// Machado, Oliveira & Fernandes 2009, severity 1.0, on linear RGB.
const Matrix kDeutan{{{0.367322, 0.860646, -0.227968}, {0.280085, 0.672501, 0.047413}, {-0.011820, 0.042940, 0.968881}}};
const Matrix kProtan{{{0.152286, 1.052583, -0.204868}, {0.114503, 0.786281, 0.099216}, {-0.003882, -0.048116, 1.051998}}};
const Matrix kTritan{{{1.255528, -0.076749, -0.178779}, {-0.078411, 0.930809, 0.147602}, {0.004733, 0.691367, 0.303900}}};

std::array<double, 3> seen(const render::Rgba& c, const Matrix* m) {
  const std::array<double, 3> rgb{c.r, c.g, c.b};
  if (!m) return rgb;
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i) {
    double v = 0;
    for (int j = 0; j < 3; ++j) v += (*m)[i][j] * linear(rgb[j]);
    out[i] = gamma(std::clamp(v, 0.0, 1.0));
  }
  return out;
}

double delta_e(const render::Rgba& a, const render::Rgba& b, const Matrix* m) {
  const auto p = lab(seen(a, m)), q = lab(seen(b, m));
  return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
}

core::Pose s_goal() { return {30, 26, 0}; }

// --- a run-like scene: a slot at the end of a long road, every layer drawn ---
core::Scenario long_road() {
  core::Scenario s;
  s.car = test::mid_size_car();
  s.bounds = {0, 120, 0, 60};
  s.init = {20, 30, 0};
  s.goal = {30, 26, 0};
  s.obstacles.segments.push_back({{0, 58}, {120, 58}});  // walls along every edge: they run through every corner
  s.obstacles.segments.push_back({{0, 2}, {120, 2}});
  s.obstacles.segments.push_back({{2, 0}, {2, 60}});
  s.obstacles.segments.push_back({{118, 0}, {118, 60}});
  s.obstacles.polygons.push_back({{{23, 24}, {26, 24}, {26, 28}, {23, 28}}});  // the car in front of the slot
  s.obstacles.circles.push_back({{100, 50}, 3.0});                             // far away
  return s;
}

core::Path path_with_cusps(double cusp_spacing_m) {
  core::Path p;
  for (double x = 20; x <= 32; x += 0.05) p.points.push_back({{x, 30 - (x - 20) / 3, 0}, core::Direction::forward, 0});
  // Back and forth near the goal: each leg cusp_spacing_m long.
  for (int leg = 0; leg < 4; ++leg)
    for (double d = 0; d <= cusp_spacing_m; d += 0.01)
      p.points.push_back({{32 - (leg % 2 ? cusp_spacing_m - d : d), 26, 0},
                          leg % 2 ? core::Direction::forward : core::Direction::reverse, 0});
  return p;
}

render::SceneLayers every_layer(double cusp_spacing_m) {
  render::SceneLayers L;
  L.path = path_with_cusps(cusp_spacing_m);
  L.path_before_opt = L.path;
  L.tree = {{{20, 30, 0}, {40, 40, 0}}, {{20, 30, 0}, {10, 20, 0}}};
  for (const auto& p : L.path.points) L.trace.push_back(p.pose);
  L.car = s_goal();
  L.lookahead = V{31, 26};
  L.title = "a slot at the end of a long road";
  L.hud = {"t 12.34 s", "speed +0.70 m/s", "gear R", "steer +0.123 rad", "clearance 0.456 m", "video at 2x speed"};
  L.verdict = true;
  return L;
}

}  // namespace

TEST(Palette, EveryLayerHasItsRowAndTheColoursStayApartForEveryReader) {
  for (const auto& style : render::kLayerStyles) EXPECT_EQ(render::style_of(style.layer).layer, style.layer);
  const std::pair<const char*, const Matrix*> readers[] = {
      {"as seen", nullptr}, {"deuteranopia", &kDeutan}, {"protanopia", &kProtan}, {"tritanopia", &kTritan}};
  for (const auto& [reader, m] : readers) {
    const double at_least = m ? 9.0 : 14.0;  // CIE76 distance; 2.3 is a just-noticeable difference
    for (std::size_t i = 0; i < render::kLayerStyles.size(); ++i) {
      const auto& a = render::kLayerStyles[i];
      EXPECT_GE(delta_e(a.colour, render::kBackground, m), at_least) << a.legend << " on the background, " << reader;
      for (std::size_t j = i + 1; j < render::kLayerStyles.size(); ++j) {
        const auto& b = render::kLayerStyles[j];
        EXPECT_GE(delta_e(a.colour, b.colour, m), at_least) << a.legend << " / " << b.legend << ", " << reader;
      }
    }
  }
}

class SceneAtSize : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(SceneAtSize, OverlaysNeverOverlapAndStayInside) {
  const auto [w, h] = GetParam();
  auto gl = render::create_context(render::Backend::osmesa);
  const render::SceneLayers L = every_layer(0.05);
  render::SceneRenderer renderer(*gl, long_road(), L, w, h);
  const render::Image img = renderer.render(L);
  const render::Overlays& o = renderer.overlays();
  std::vector<std::pair<const char*, render::PixelRect>> drawn{{"hud", o.hud}, {"scale bar", o.scale_bar}};
  for (const auto& [name, r] : {std::pair{"banner", o.banner}, {"legend", o.legend}, {"zoom", o.zoom}, {"overview", o.overview}})
    if (r) drawn.push_back({name, *r});
  ASSERT_TRUE(o.banner);
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    EXPECT_TRUE(drawn[i].second.inside(w, h)) << drawn[i].first;
    for (std::size_t j = i + 1; j < drawn.size(); ++j)
      EXPECT_FALSE(drawn[i].second.overlaps(drawn[j].second)) << drawn[i].first << " overlaps " << drawn[j].first;
  }
  if (o.legend) {
    EXPECT_LE(o.legend->width() * static_cast<double>(o.legend->height()), render::kMaxLegendShare * w * h);
    // Its backdrop: the strip left of the swatches is light everywhere, though walls run through every corner.
    for (int y = o.legend->y0 + 2; y < o.legend->y1 - 2; ++y)
      for (int x = o.legend->x0 + 2; x < o.legend->x0 + 4; ++x)
        ASSERT_GT(img.pixel(x, y)[0], 225) << "legend backdrop at " << x << "," << y;
  }
  if (w >= 1280) {
    EXPECT_TRUE(o.legend) << "a full-size picture has its legend";
    EXPECT_TRUE(o.zoom) << "cusps 5 cm apart get a zoomed inset";
    EXPECT_TRUE(o.overview) << "the frame shows a small part of a 120 m scene";
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, SceneAtSize, ::testing::Values(std::pair{1280, 720}, std::pair{320, 180}),
                         [](const auto& p) { return std::to_string(p.param.first) + "x" + std::to_string(p.param.second); });

TEST(SceneLayout, TheLegendListsOnlyWhatIsDrawn) {
  auto gl = render::create_context(render::Backend::osmesa);
  render::SceneLayers L;
  L.path = path_with_cusps(3.0);  // forward and reverse, cusps; no tree, no trace, no car
  render::SceneRenderer renderer(*gl, long_road(), L, 1280, 720);
  (void)renderer.render(L);
  const auto& listed = renderer.overlays().legend_layers;
  auto has = [&](render::Layer l) { return std::find(listed.begin(), listed.end(), l) != listed.end(); };
  using render::Layer;
  for (Layer l : {Layer::obstacle, Layer::start, Layer::goal, Layer::path_forward, Layer::path_reverse, Layer::cusp})
    EXPECT_TRUE(has(l)) << render::style_of(l).legend;
  for (Layer l : {Layer::tree, Layer::path_before_opt, Layer::trace, Layer::car, Layer::lookahead})
    EXPECT_FALSE(has(l)) << render::style_of(l).legend;
}

TEST(SceneLayout, TextGrowsWithTheImage) {
  auto gl = render::create_context(render::Backend::osmesa);
  const render::SceneLayers L = every_layer(3.0);
  render::SceneRenderer small(*gl, long_road(), L, 1280, 720), large(*gl, long_road(), L, 3840, 2160);
  (void)small.render(L);
  (void)large.render(L);
  const double ratio = static_cast<double>(large.overlays().hud.height()) / small.overlays().hud.height();
  EXPECT_NEAR(ratio, 3.0, 0.4);
}

TEST(SceneFraming, TheCameraFramesTheManoeuvreWithAMargin) {
  auto gl = render::create_context(render::Backend::osmesa);
  const core::Scenario s = long_road();
  const render::SceneLayers L = every_layer(3.0);
  render::SceneRenderer renderer(*gl, s, L, 1280, 720);
  (void)renderer.render(L);
  const render::Camera& cam = renderer.camera();
  const double margin_px = 0.5 * render::kFrameMarginMetres * cam.pixels_per_metre();
  for (const auto& p : L.path.points) {
    const V px = cam.to_pixel(p.pose.position());
    EXPECT_GT(px.x(), margin_px);
    EXPECT_LT(px.x(), 1280 - margin_px);
    EXPECT_GT(px.y(), margin_px);
    EXPECT_LT(px.y(), 720 - margin_px);
  }
  // Zoomed in on the manoeuvre: several times the scale that fits the 120 m scene.
  EXPECT_GT(cam.pixels_per_metre(), 4.0 * render::Camera(s.bounds, 1280, 720, 12.0).pixels_per_metre());
  // The circle 70 m away is not what the camera shows.
  EXPECT_GT(cam.to_pixel({100, 50}).x(), 1280.0);
}

TEST(SceneFraming, NoZoomInsetWhereCuspsStandApart) {
  auto gl = render::create_context(render::Backend::osmesa);
  const render::SceneLayers L = every_layer(3.0);
  render::SceneRenderer renderer(*gl, long_road(), L, 1280, 720);
  (void)renderer.render(L);
  EXPECT_FALSE(renderer.overlays().zoom);
}

TEST(SceneFraming, TheZoomInsetMagnifiesCrowdedCusps) {
  auto gl = render::create_context(render::Backend::osmesa);
  render::SceneLayers L = every_layer(0.05);
  L.car.reset();  // nothing over the cusps
  L.trace.clear();
  render::SceneRenderer renderer(*gl, long_road(), L, 1280, 720);
  const render::Image img = renderer.render(L);
  const auto zoom = renderer.overlays().zoom;
  ASSERT_TRUE(zoom);
  // The cusps' yellow shows inside the inset.
  const render::Rgba cusp = render::colour_of(render::Layer::cusp);
  int yellow = 0;
  for (int y = zoom->y0; y < zoom->y1; ++y)
    for (int x = zoom->x0; x < zoom->x1; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      yellow += std::abs(p[0] - 255 * cusp.r) < 12 && std::abs(p[1] - 255 * cusp.g) < 12 && std::abs(p[2] - 255 * cusp.b) < 12;
    }
  EXPECT_GT(yellow, 50);
}
