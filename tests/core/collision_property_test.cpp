// Property: the exact check agrees with dense sampling of the footprint on
// 100,000 random poses and obstacles. Sampling at spacing h finds every
// overlap within h of a sample, so where the exact clearance exceeds h they
// must agree exactly, and an exact "free" must never meet a sampled point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "parkstack/core/collision.hpp"
#include "parkstack/core/random.hpp"

using namespace parkstack::core;
using V = Eigen::Vector2d;

namespace {

constexpr double kH = 0.05;  // sampling spacing over the footprint (m)

std::vector<V> footprint_samples(const CarParams& car, const Pose& p) {
  const FootprintBox b = footprint_box(car);
  std::vector<V> pts;
  const int nx = static_cast<int>(std::ceil((b.x_max - b.x_min) / kH));
  const int ny = static_cast<int>(std::ceil((b.y_max - b.y_min) / kH));
  const double c = std::cos(p.heading), s = std::sin(p.heading);
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j) {
      const double lx = b.x_min + (b.x_max - b.x_min) * i / nx;
      const double ly = b.y_min + (b.y_max - b.y_min) * j / ny;
      pts.push_back({p.x + c * lx - s * ly, p.y + s * lx + c * ly});
    }
  return pts;
}

// Minimum over samples of the distance to the obstacle set (0 inside a circle or polygon).
double sampled_distance(const std::vector<V>& pts, const Obstacles& o) {
  double best = std::numeric_limits<double>::infinity();
  for (const V& q : pts) {
    for (const auto& c : o.circles) best = std::min(best, std::max(0.0, (q - c.center).norm() - c.radius));
    for (const auto& s : o.segments) best = std::min(best, point_segment_distance(q, s.a, s.b));
    for (const auto& poly : o.polygons) {
      if (point_in_polygon(q, poly.points)) return 0.0;
      const std::size_t n = poly.points.size();
      for (std::size_t i = 0; i < n; ++i)
        best = std::min(best, point_segment_distance(q, poly.points[i], poly.points[(i + 1) % n]));
    }
  }
  return best;
}

Obstacles random_obstacles(Rng& rng) {
  Obstacles o;
  const int kind = static_cast<int>(rng.next() % 3);
  const V c(rng.uniform(-4, 4), rng.uniform(-4, 4));
  if (kind == 0) {
    o.circles.push_back({c, rng.uniform(0.05, 2.0)});
  } else if (kind == 1) {
    const double a = rng.uniform(0, 2 * std::numbers::pi), len = rng.uniform(0.1, 6.0);
    o.segments.push_back({c, c + len * V(std::cos(a), std::sin(a))});
  } else {
    // A star-shaped polygon (often concave) around c.
    const int n = 3 + static_cast<int>(rng.next() % 6);
    Polygon p;
    for (int k = 0; k < n; ++k) {
      const double a = 2 * std::numbers::pi * k / n;
      const double r = rng.uniform(0.2, 2.5);
      p.points.push_back(c + r * V(std::cos(a), std::sin(a)));
    }
    o.polygons.push_back(p);
  }
  return o;
}

}  // namespace

// Each property holds with either broad phase (collision.hpp's BroadPhase).
class CollisionProperty : public ::testing::TestWithParam<BroadPhase> {};
INSTANTIATE_TEST_SUITE_P(BroadPhases, CollisionProperty, ::testing::Values(BroadPhase::every_edge, BroadPhase::grid),
                         [](const auto& param_info) { return param_info.param == BroadPhase::grid ? "grid" : "every_edge"; });

TEST_P(CollisionProperty, ExactAgreesWithDenseSamplingOn100kCases) {
  const CarParams car = paper_car();
  const Bounds wide{-100, 100, -100, 100};
  Rng rng(20261213);
  int collisions = 0, disagreements = 0, clearance_errors = 0;
  constexpr int kCases = 100000;
  for (int i = 0; i < kCases; ++i) {
    const Obstacles o = random_obstacles(rng);
    const Pose p{rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-std::numbers::pi, std::numbers::pi)};
    const CollisionChecker checker(car, wide, o, GetParam());
    const bool exact = checker.collides(p);
    const double clearance = checker.clearance(p);
    const double sampled = sampled_distance(footprint_samples(car, p), o);
    collisions += exact;
    // A sample on an obstacle means the exact check must say collision.
    if (sampled == 0.0 && !exact) ++disagreements;
    // An exact collision lies within h / sqrt(2) of some sample.
    if (exact && sampled > kH) ++disagreements;
    // Away from the band, "free" is free in both.
    if (!exact && clearance > kH && sampled == 0.0) ++disagreements;
    // The exact clearance is a lower bound of the sampled one, within the sampling error.
    if (clearance > sampled + 1e-9 || (!exact && sampled - clearance > kH)) ++clearance_errors;
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_EQ(clearance_errors, 0);
  // Both outcomes are well represented, so the agreement means something.
  EXPECT_GT(collisions, kCases / 5);
  EXPECT_LT(collisions, kCases * 4 / 5);
}

TEST_P(CollisionProperty, FreeDistanceIsTheDistanceToTheNearestObstacleOrBound) {
  // Oracle: the brute-force distance of a single point (sampled_distance, no box
  // pruning), and its distance to the bounds' edges; 0 outside the bounds.
  const Bounds bounds{-5, 5, -4, 4};
  Rng rng(20261217);
  int zero = 0, positive = 0;
  for (int i = 0; i < 100000; ++i) {
    Obstacles o = random_obstacles(rng);
    const Obstacles more = random_obstacles(rng);  // two kinds at once, for the pruning
    o.circles.insert(o.circles.end(), more.circles.begin(), more.circles.end());
    o.segments.insert(o.segments.end(), more.segments.begin(), more.segments.end());
    o.polygons.insert(o.polygons.end(), more.polygons.begin(), more.polygons.end());
    const V p(rng.uniform(-5.5, 5.5), rng.uniform(-4.5, 4.5));
    const CollisionChecker checker(paper_car(), bounds, o, GetParam());
    const bool inside = p.x() > bounds.x_min && p.x() < bounds.x_max && p.y() > bounds.y_min && p.y() < bounds.y_max;
    const double to_bounds = std::min({p.x() - bounds.x_min, bounds.x_max - p.x(), p.y() - bounds.y_min, bounds.y_max - p.y()});
    const double expected = inside ? std::min(to_bounds, sampled_distance({p}, o)) : 0.0;
    ASSERT_NEAR(checker.free_distance(p), expected, 1e-12) << "case " << i;
    (expected > 0.0 ? positive : zero)++;
  }
  EXPECT_GT(zero, 10000);  // inside obstacles and outside the bounds, often
  EXPECT_GT(positive, 50000);
}

TEST(CollisionBroadPhase, TheGridAnswersAsEveryEdgeDoesToTheBit) {
  // Oracle: the same checker testing every edge. Crowded scenes (20-60 obstacles,
  // some across the bounds, which are random too), poses and points all over them.
  Rng rng(20261218);
  int collisions = 0, free = 0;
  for (int scene = 0; scene < 200; ++scene) {
    const double w = rng.uniform(4, 40), h = rng.uniform(4, 40);
    const Bounds bounds{-w / 2, w / 2, -h / 2, h / 2};
    Obstacles o;
    const int n = 20 + static_cast<int>(rng.next() % 41);
    for (int k = 0; k < n; ++k) {
      Obstacles one = random_obstacles(rng);
      const V shift(rng.uniform(-w / 2, w / 2), rng.uniform(-h / 2, h / 2));
      for (auto& c : one.circles) c.center += shift;
      for (auto& s : one.segments) s.a += shift, s.b += shift;
      for (auto& p : one.polygons)
        for (auto& q : p.points) q += shift;
      o.circles.insert(o.circles.end(), one.circles.begin(), one.circles.end());
      o.segments.insert(o.segments.end(), one.segments.begin(), one.segments.end());
      o.polygons.insert(o.polygons.end(), one.polygons.begin(), one.polygons.end());
    }
    const CollisionChecker every_edge(paper_car(), bounds, o, BroadPhase::every_edge);
    const CollisionChecker grid(paper_car(), bounds, o, BroadPhase::grid);
    for (int i = 0; i < 500; ++i) {
      const Pose p{rng.uniform(-w / 2, w / 2), rng.uniform(-h / 2, h / 2), rng.uniform(-std::numbers::pi, std::numbers::pi)};
      const bool expected = every_edge.collides(p);
      ASSERT_EQ(grid.collides(p), expected) << "scene " << scene << " pose " << i;
      (expected ? collisions : free)++;
      const V q(rng.uniform(-w / 2, w / 2), rng.uniform(-h / 2, h / 2));
      ASSERT_EQ(grid.free_distance(q), every_edge.free_distance(q)) << "scene " << scene << " point " << i;
    }
  }
  // Inside the bounds, both answers are common.
  EXPECT_GT(free, 5000);
  EXPECT_GT(collisions, 5000);
}

TEST(CollisionBroadPhase, BoundsTooWideForTheGridsCellsStillAnswer) {
  // Bounds whose width overflows a double: one cell, the same answers as every edge.
  Rng rng(20261219);
  Obstacles o;
  for (int k = 0; k < 30; ++k) {
    const Obstacles one = random_obstacles(rng);
    o.segments.insert(o.segments.end(), one.segments.begin(), one.segments.end());
    o.polygons.insert(o.polygons.end(), one.polygons.begin(), one.polygons.end());
  }
  const Bounds huge{-1e308, 1e308, -1e308, 1e308};
  const CollisionChecker every_edge(paper_car(), huge, o, BroadPhase::every_edge);
  const CollisionChecker grid(paper_car(), huge, o, BroadPhase::grid);
  for (int i = 0; i < 2000; ++i) {
    const Pose p{rng.uniform(-6, 6), rng.uniform(-6, 6), rng.uniform(-std::numbers::pi, std::numbers::pi)};
    ASSERT_EQ(grid.collides(p), every_edge.collides(p)) << i;
    ASSERT_EQ(grid.free_distance(p.position()), every_edge.free_distance(p.position())) << i;
  }
}
