// Pixel facts of a known scene: obstacle, car and path pixels are where the
// camera puts them, in the right colours; the image is neither upside down nor
// blank; OSMesa and EGL give the same image within a small tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "parkstack/render/gl_context.hpp"
#include "parkstack/render/scene.hpp"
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
  const render::Image img = render::render_scene(*gl, s, known_layers(), 1280, 720);
  const render::Camera cam(s.bounds, 1280, 720);
  ASSERT_EQ(img.width, 1280);
  ASSERT_EQ(img.height, 720);
  EXPECT_TRUE(near_colour(at(img, cam, {8, 15}), render::colours::obstacle));     // circle centre
  EXPECT_TRUE(near_colour(at(img, cam, {8.5, 3.5}), render::colours::obstacle));  // inside the polygon
  EXPECT_TRUE(near_colour(at(img, cam, {8, 9}), render::colours::background));    // between them
  EXPECT_TRUE(near_colour(at(img, cam, {20, 10}), render::colours::forward));     // on the path
  EXPECT_TRUE(near_colour(at(img, cam, {20, 11}), render::colours::background));  // beside it
  // The car body (blended over the background) is darker and bluer than the background.
  const std::uint8_t* car = at(img, cam, {31.5, 5.35});  // clear of the wheels and the heading line
  EXPECT_LT(car[0], 120);
  EXPECT_GT(car[2], car[0]);
  // Not upside down: the circle (y = 15) is in the top half, the polygon (y = 3.5) in the bottom half.
  EXPECT_LT(cam.to_pixel({8, 15}).y(), 360.0);
  EXPECT_GT(cam.to_pixel({8, 3.5}).y(), 360.0);
  EXPECT_TRUE(near_colour(img.pixel(static_cast<int>(cam.to_pixel({8, 15}).x()), 720 - 1 - static_cast<int>(cam.to_pixel({8, 15}).y())),
                          render::colours::background));  // its mirror image is empty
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
