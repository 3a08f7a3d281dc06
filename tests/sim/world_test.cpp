// Two independent collision implementations agree: core's exact check and
// Box2D's overlap test, on 100,000 random poses and obstacle sets, away from a
// 1 mm band around touching.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "parkstack/core/collision.hpp"
#include "parkstack/core/random.hpp"
#include "parkstack/sim/world.hpp"
#include "test_support.hpp"

using namespace parkstack;
using V = Eigen::Vector2d;

namespace {

core::Scenario random_scenario(core::Rng& rng) {
  core::Scenario s;
  s.car = test::mid_size_car();
  s.bounds = {-100, 100, -100, 100};
  const int n = 1 + static_cast<int>(rng.next() % 3);
  for (int i = 0; i < n; ++i) {
    const V c(rng.uniform(-5, 5), rng.uniform(-5, 5));
    switch (rng.next() % 3) {
      case 0: s.obstacles.circles.push_back({c, rng.uniform(0.05, 1.5)}); break;
      case 1: {
        const double a = rng.uniform(0, 2 * std::numbers::pi), len = rng.uniform(0.2, 5.0);
        s.obstacles.segments.push_back({c, c + len * V(std::cos(a), std::sin(a))});
        break;
      }
      default: {  // star-shaped, often concave: exercises Box2D's triangulated polygons
        core::Polygon p;
        const int k = 3 + static_cast<int>(rng.next() % 7);
        for (int j = 0; j < k; ++j) {
          const double a = 2 * std::numbers::pi * j / k;
          p.points.push_back(c + rng.uniform(0.3, 3.0) * V(std::cos(a), std::sin(a)));
        }
        s.obstacles.polygons.push_back(p);
      }
    }
  }
  return s;
}

}  // namespace

TEST(WorldAgreement, Box2dOverlapMatchesTheExactCheckOn100kPoses) {
  core::Rng rng(424242);
  int compared = 0, contacts = 0, disagreements = 0, clearance_off = 0;
  for (int scene = 0; scene < 2000; ++scene) {
    const core::Scenario s = random_scenario(rng);
    sim::World world(s);
    core::CarParams grown = s.car, shrunk = s.car;
    grown.safety_margin = 1e-3;
    shrunk.safety_margin = -1e-3;
    const core::CollisionChecker exact(s.car, s.bounds, s.obstacles), outer(grown, s.bounds, s.obstacles),
        inner(shrunk, s.bounds, s.obstacles);
    for (int k = 0; k < 50; ++k) {
      const core::Pose p{rng.uniform(-6, 6), rng.uniform(-6, 6), rng.uniform(-std::numbers::pi, std::numbers::pi)};
      if (outer.collides(p) != inner.collides(p)) continue;  // within 1 mm of touching
      ++compared;
      const bool want = exact.collides(p);
      const sim::Probe got = world.probe(p);
      contacts += want;
      if (got.contact != want) ++disagreements;
      if (!want && std::abs(got.clearance_m - exact.clearance(p)) > 1e-3) ++clearance_off;
    }
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_EQ(clearance_off, 0);
  EXPECT_GT(compared, 95000);
  EXPECT_GT(contacts, compared / 5);
  EXPECT_LT(contacts, compared * 4 / 5);
}
