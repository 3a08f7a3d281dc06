// Property: the exact check agrees with dense sampling of the footprint on
// 100,000 random poses and obstacles. Sampling at spacing h finds every
// overlap within h of a sample, so where the exact clearance exceeds h they
// must agree exactly, and an exact "free" must never meet a sampled point.
#include <gtest/gtest.h>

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

TEST(CollisionProperty, ExactAgreesWithDenseSamplingOn100kCases) {
  const CarParams car = paper_car();
  const Bounds wide{-100, 100, -100, 100};
  Rng rng(20261213);
  int collisions = 0, disagreements = 0, clearance_errors = 0;
  constexpr int kCases = 100000;
  for (int i = 0; i < kCases; ++i) {
    const Obstacles o = random_obstacles(rng);
    const Pose p{rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-std::numbers::pi, std::numbers::pi)};
    const CollisionChecker checker(car, wide, o);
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
