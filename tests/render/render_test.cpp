// Pixel facts of a known scene: obstacle, car and path pixels are where the
// camera puts them, in the right colours; the image is neither upside down nor
// blank; OSMesa and EGL give the same image within a small tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "parkstack/core/error.hpp"
#include "parkstack/render/gl_context.hpp"
#include "parkstack/render/scene.hpp"
#include "resident_driver.hpp"
#include "test_support.hpp"

using namespace parkstack;
using V = Eigen::Vector2d;

namespace {


core::Scenario known_scene() {
  core::Scenario s;
  s.car = test::mid_size_car();
  s.bounds = {0, 40, 0, 20};
  s.init = {30, 5, 0};
  s.goal = {30, 15, 0};
  s.obstacles.circles.push_back({{8, 15}, 2.0});  // top left of the world
  s.obstacles.polygons.push_back({{{5, 2}, {12, 2}, {12, 5}, {5, 5}}});  // bottom left
  return s;
}

render::SceneLayers known_layers() {
  render::SceneLayers L;
  for (double x = 15; x <= 25; x += 0.1) L.path.points.push_back({{x, 10, 0}, core::Direction::forward, 0});
  L.car = core::Pose{30, 5, 0};
  return L;
}

bool near_colour(const std::uint8_t* p, const render::Rgba& c, int tolerance = 12) {
  return std::abs(p[0] - 255.0 * c.r) <= tolerance && std::abs(p[1] - 255.0 * c.g) <= tolerance &&
         std::abs(p[2] - 255.0 * c.b) <= tolerance;
}

const std::uint8_t* at(const render::Image& img, const render::Camera& cam, const V& world) {
  const V px = cam.to_pixel(world);
  return img.pixel(static_cast<int>(px.x()), static_cast<int>(px.y()));
}

}  // namespace

TEST(Camera, FitsTheBoundsAndKeepsNorthUp) {
  const render::Camera cam(core::Bounds{0, 40, 0, 20}, 1280, 720, 40.0);
  EXPECT_NEAR(cam.pixels_per_metre(), 30.0, 1e-12);  // (1280 - 80) / 40 < (720 - 80) / 20
  EXPECT_LT(cam.to_pixel({0, 20}).y(), cam.to_pixel({0, 0}).y());  // larger y is higher up
  EXPECT_NEAR(cam.to_pixel({20, 10}).x(), 640.0, 1e-9);
  EXPECT_NEAR(cam.to_pixel({20, 10}).y(), 360.0, 1e-9);
}

class Render : public ::testing::TestWithParam<render::Backend> {};

TEST_P(Render, PixelsAreWhereTheCameraPutsThem) {
  auto gl = render::create_context(GetParam());
  const core::Scenario s = known_scene();
  render::SceneLayers L = known_layers();
  L.frame = s.bounds;  // the whole scene, so the obstacles at its left are in the picture
  render::SceneRenderer renderer(*gl, s, L, 1280, 720);
  const render::Image img = renderer.render(L);
  const render::Camera& cam = renderer.camera();
  ASSERT_EQ(img.width, 1280);
  ASSERT_EQ(img.height, 720);
  const render::Rgba obstacle = render::colour_of(render::Layer::obstacle);
  EXPECT_TRUE(near_colour(at(img, cam, {8, 15}), obstacle));     // circle centre
  EXPECT_TRUE(near_colour(at(img, cam, {8.5, 3.5}), obstacle));  // inside the polygon
  EXPECT_TRUE(near_colour(at(img, cam, {8, 9}), render::kBackground));    // between them
  EXPECT_TRUE(near_colour(at(img, cam, {20, 10}), render::colour_of(render::Layer::path_forward)));  // on the path
  EXPECT_TRUE(near_colour(at(img, cam, {20, 11}), render::kBackground));  // beside it
  // The car body is translucent vermillion over the background: redder than it, and still light.
  const std::uint8_t* car = at(img, cam, {31.5, 5.35});  // clear of the wheels and the heading line
  EXPECT_GT(car[0], car[2] + 20);
  EXPECT_GT(car[1], 150);
  // Not upside down: the circle (y = 15) is in the top half, the polygon (y = 3.5) in the bottom half.
  EXPECT_LT(cam.to_pixel({8, 15}).y(), 360.0);
  EXPECT_GT(cam.to_pixel({8, 3.5}).y(), 360.0);
  EXPECT_TRUE(near_colour(img.pixel(static_cast<int>(cam.to_pixel({8, 15}).x()), 720 - 1 - static_cast<int>(cam.to_pixel({8, 15}).y())),
                          render::kBackground));  // its mirror image is empty
}

TEST_P(Render, AgentsTheirTrailsAndTheTrackedPointsAreDrawn) {
  auto gl = render::create_context(GetParam());
  core::Scenario s = known_scene();
  core::Agent walker;
  walker.name = "walker";
  walker.waypoints = {{{20.0, 4.0}, 0.0, 0.0, false}};
  s.agents.push_back(walker);
  render::SceneLayers L = known_layers();
  L.frame = s.bounds;
  render::SceneLayers::Agent a;
  a.outline.circles.push_back({{20.0, 4.0}, 0.5});
  a.trail = {{14.0, 4.0}, {19.0, 4.0}};
  L.agents.push_back(a);
  L.seen = {{25.0, 15.0}};
  render::SceneRenderer renderer(*gl, s, L, 1280, 720);
  const render::Image img = renderer.render(L);
  const render::Camera& cam = renderer.camera();
  EXPECT_TRUE(near_colour(at(img, cam, {20.0, 4.0}), render::colour_of(render::Layer::agent)));
  EXPECT_TRUE(near_colour(at(img, cam, {16.0, 4.0}), render::colour_of(render::Layer::agent_trail)));
  EXPECT_TRUE(near_colour(at(img, cam, {25.0, 15.0}), render::colour_of(render::Layer::seen)));
  EXPECT_TRUE(near_colour(at(img, cam, {16.0, 4.6}), render::kBackground));  // beside the trail
}

TEST_P(Render, IsNotBlankAndHasText) {
  auto gl = render::create_context(GetParam());
  render::SceneLayers L = known_layers();
  L.hud = {"t 1.00 s"};
  L.verdict = true;
  const render::Image img = render::render_scene(*gl, known_scene(), L, 640, 360);
  int dark = 0;
  for (int y = 0; y < 30; ++y)  // the HUD's first line sits in the top 30 rows, left
    for (int x = 0; x < 120; ++x) dark += img.pixel(x, y)[0] < 100;
  EXPECT_GT(dark, 20);
}

INSTANTIATE_TEST_SUITE_P(Backends, Render, ::testing::Values(render::Backend::osmesa, render::Backend::egl),
                         [](const auto& p) { return std::string(render::to_string(p.param)); });

TEST(Render, BothBackendsGiveTheSameImage) {
  auto osmesa = render::create_context(render::Backend::osmesa);
  const render::Image a = render::render_scene(*osmesa, known_scene(), known_layers(), 640, 360);
  osmesa.reset();
  auto egl = render::create_context(render::Backend::egl);
  const render::Image b = render::render_scene(*egl, known_scene(), known_layers(), 640, 360);
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) differing += std::abs(a.rgba[i] - b.rgba[i]) > 8;
  EXPECT_LT(differing, a.rgba.size() / 1000);  // under 0.1 % of channels differ visibly
}

// Every layer, text included, at sizes from a thumbnail to 4K: the legend, HUD,
// scale bar and banner reach past the edges of the small ones, and every write
// is clipped (an unchecked one throws, or trips ASan in the asan run).
class RenderSize : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(RenderSize, EveryLayerDrawsWithinTheImage) {
  const auto [w, h] = GetParam();
  auto gl = render::create_context(render::Backend::osmesa);
  render::SceneLayers L = known_layers();
  L.tree = {{{15, 10, 0}, {18, 14, 0}}, {{15, 10, 0}, {12, 6, 0}}};
  L.path_before_opt = L.path;
  L.trace = {{15, 10, 0}, {20, 10.1, 0}};
  L.lookahead = V{21, 10};
  L.hud = {"t 12.34 s   speed 0.70 m/s   steer 0.123 rad", "clearance 0.456 m   replans 1"};
  L.title = "a title long enough to run off a thumbnail";
  L.verdict = false;
  render::SceneRenderer renderer(*gl, known_scene(), L, w, h);
  const render::Image img = renderer.render(L);
  ASSERT_EQ(img.width, w);
  ASSERT_EQ(img.height, h);
  ASSERT_EQ(img.rgba.size(), static_cast<std::size_t>(w) * h * 4);
  // Something is drawn at every size, and the path shows at its pixel.
  EXPECT_NE(std::count(img.rgba.begin(), img.rgba.end(), img.rgba[0]), static_cast<std::ptrdiff_t>(img.rgba.size()));
  if (w < 320) return;  // a thumbnail's markers (lookahead, car) are wider than the path's pixel
  const render::Camera& cam = renderer.camera();
  const V on_path = cam.to_pixel({20, 10});
  const std::uint8_t* p = img.pixel(std::clamp(static_cast<int>(on_path.x()), 0, w - 1),
                                    std::clamp(static_cast<int>(on_path.y()), 0, h - 1));
  EXPECT_GT(p[2], p[0]) << "no path colour at the path's pixel";
}

INSTANTIATE_TEST_SUITE_P(Sizes, RenderSize,
                         ::testing::Values(std::pair{16, 16}, std::pair{64, 64}, std::pair{1280, 720},
                                           std::pair{3840, 2160}),
                         [](const auto& p) { return std::to_string(p.param.first) + "x" + std::to_string(p.param.second); });

TEST(Image, WritesAreClippedAndReadsChecked) {
  render::Image img{4, 3, std::vector<std::uint8_t>(4 * 3 * 4, 0)};
  img.fill_rect(-10, -10, 100, 2, {1, 1, 1, 1});  // the top two rows, whatever the rectangle says
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) EXPECT_EQ(img.pixel(x, y)[0], y < 2 ? 255 : 0) << x << "," << y;
  img.blend(-1, 0, {0, 0, 0, 1}, 1.0f);  // outside: nothing
  img.blend(4, 2, {1, 1, 1, 1}, 1.0f);
  EXPECT_EQ(img.pixel(3, 2)[0], 0);
  EXPECT_THROW((void)img.pixel(4, 0), std::out_of_range);
  EXPECT_THROW((void)img.pixel(0, -1), std::out_of_range);
}

TEST(Render, ASizeOutsideTheCanvasLimitsIsAClearError) {
  auto gl = render::create_context(render::Backend::osmesa);
  EXPECT_THROW(render::render_scene(*gl, known_scene(), known_layers(), 0, 10), core::InputError);
  EXPECT_THROW(render::render_scene(*gl, known_scene(), known_layers(), 10, render::kMaxImageSide + 1), core::InputError);
}
