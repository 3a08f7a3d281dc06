#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "parkstack/core/geometry.hpp"
#include "parkstack/core/pose.hpp"

using namespace parkstack::core;
using V = Eigen::Vector2d;

TEST(Angles, NormaliseToHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(normalize_angle(std::numbers::pi), std::numbers::pi);
  EXPECT_DOUBLE_EQ(normalize_angle(-std::numbers::pi), std::numbers::pi);
  EXPECT_NEAR(normalize_angle(-6.12), -6.12 + 2 * std::numbers::pi, 1e-12);
  EXPECT_NEAR(normalize_angle(7.0), 7.0 - 2 * std::numbers::pi, 1e-12);
  EXPECT_NEAR(heading_difference(3.1, -3.1), 2 * std::numbers::pi - 6.2, 1e-12);
}

TEST(Segments, IntersectIncludingTouching) {
  EXPECT_TRUE(segments_intersect(V(0, 0), V(2, 2), V(0, 2), V(2, 0)));
  EXPECT_TRUE(segments_intersect(V(0, 0), V(1, 0), V(1, 0), V(2, 5)));  // shared endpoint
  EXPECT_TRUE(segments_intersect(V(0, 0), V(2, 0), V(1, 0), V(3, 0)));  // collinear overlap
  EXPECT_FALSE(segments_intersect(V(0, 0), V(1, 0), V(2, 0), V(3, 0)));  // collinear apart
  EXPECT_FALSE(segments_intersect(V(0, 0), V(1, 1), V(0, 1), V(0.4, 0.6)));
}

TEST(SegmentBox, MeetsAndDistance) {
  const V lo(0, 0), hi(2, 1);
  EXPECT_TRUE(segment_meets_box(V(-1, 0.5), V(3, 0.5), lo, hi));  // passes through
  EXPECT_TRUE(segment_meets_box(V(0.5, 0.5), V(1, 0.6), lo, hi));  // inside
  EXPECT_TRUE(segment_meets_box(V(-1, 1), V(3, 1), lo, hi));       // along the top edge
  EXPECT_TRUE(segment_meets_box(V(2, 1), V(3, 3), lo, hi));        // touches a corner
  EXPECT_FALSE(segment_meets_box(V(-1, 1.5), V(3, 1.5), lo, hi));
  EXPECT_NEAR(segment_box_distance(V(-1, 1.5), V(3, 1.5), lo, hi), 0.5, 1e-12);
  EXPECT_NEAR(segment_box_distance(V(3, 2), V(4, 2), lo, hi), std::hypot(1.0, 1.0), 1e-12);
  // A slanted segment nearest to the box's corner (2, 1): the line x + y = 4.
  EXPECT_NEAR(segment_box_distance(V(4, 0), V(0, 4), lo, hi), 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(segment_meets_box(V(3, 0), V(0, 3), lo, hi));  // x + y = 3 touches that corner
}

// The separating-axis test against Liang-Barsky clipping, its predecessor,
// written here as the oracle: the same answer on random segments and boxes,
// and on segments that graze a box's side or corner within 1e-9 m either way.
namespace {
bool clipped_meets_box(const V& a, const V& b, const V& lo, const V& hi) {
  const V d = b - a;
  double t0 = 0.0, t1 = 1.0;
  const auto clip = [&](double p, double q) {
    if (p == 0.0) return q >= 0.0;
    const double t = q / p;
    if (p < 0.0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    return t0 <= t1;
  };
  return clip(-d.x(), a.x() - lo.x()) && clip(d.x(), hi.x() - a.x()) && clip(-d.y(), a.y() - lo.y()) &&
         clip(d.y(), hi.y() - a.y());
}
}  // namespace

TEST(SegmentBox, SeparatingAxesAnswerAsClipping) {
  std::uint64_t state = 7;
  const auto uniform = [&](double lo, double hi) {  // splitmix64
    state += 0x9e3779b97f4a7c15ULL;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
  };
  int meets = 0, apart = 0;
  for (int i = 0; i < 200'000; ++i) {
    const V lo(uniform(-2, 0), uniform(-1, 0)), hi(uniform(0, 2), uniform(0, 1));
    V a(uniform(-4, 4), uniform(-3, 3)), b(uniform(-4, 4), uniform(-3, 3));
    if (i % 4 == 1) b = a + V(uniform(-1e-6, 1e-6), uniform(-1e-6, 1e-6));  // nearly a point
    if (i % 4 == 2) {  // along a side, 1e-9 m in or out
      const double y = hi.y() + uniform(-1e-9, 1e-9);
      a = V(uniform(-4, 4), y);
      b = V(uniform(-4, 4), y);
    }
    if (i % 4 == 3) {  // through a point 1e-9 m about the corner hi
      const V c = hi + V(uniform(-1e-9, 1e-9), uniform(-1e-9, 1e-9));
      const V dir(uniform(0.1, 1), uniform(-1, -0.1));  // down the slope past that corner
      a = c - uniform(0, 3) * dir;
      b = c + uniform(0, 3) * dir;
    }
    const bool want = clipped_meets_box(a, b, lo, hi);
    ASSERT_EQ(segment_meets_box(a, b, lo, hi), want) << i;
    (want ? meets : apart) += 1;
  }
  EXPECT_GT(meets, 50'000);
  EXPECT_GT(apart, 50'000);
}

TEST(Polygon, PointInsideConcave) {
  // A U shape opening upwards.
  const std::vector<V> u{V(0, 0), V(3, 0), V(3, 3), V(2, 3), V(2, 1), V(1, 1), V(1, 3), V(0, 3)};
  EXPECT_TRUE(point_in_polygon(V(0.5, 2), u));
  EXPECT_TRUE(point_in_polygon(V(2.5, 2), u));
  EXPECT_FALSE(point_in_polygon(V(1.5, 2), u));  // in the notch
  EXPECT_FALSE(point_in_polygon(V(4, 1), u));
  EXPECT_TRUE(polygon_is_simple(u));
  EXPECT_GT(polygon_signed_area(u), 0.0);
  const std::vector<V> clockwise(u.rbegin(), u.rend());
  EXPECT_TRUE(point_in_polygon(V(0.5, 2), clockwise));
  EXPECT_LT(polygon_signed_area(clockwise), 0.0);
}

TEST(Polygon, SimplicityRejectsBowTieAndRepeats) {
  EXPECT_FALSE(polygon_is_simple(std::vector<V>{V(0, 0), V(1, 1), V(1, 0), V(0, 1)}));
  EXPECT_FALSE(polygon_is_simple(std::vector<V>{V(0, 0), V(1, 0), V(1, 0), V(0, 1)}));
  EXPECT_FALSE(polygon_is_simple(std::vector<V>{V(0, 0), V(2, 0), V(1, 0)}));  // folds back
  EXPECT_TRUE(polygon_is_simple(std::vector<V>{V(0, 0), V(1, 0), V(0, 1)}));
}

TEST(Polygon, CleaningRemovesRepeatsTheClosingVertexAndStraightRunsOnly) {
  // An L shape as benchmark data carries it: a repeated vertex, two vertices
  // inside straight edges, and the first vertex again at the end.
  std::vector<V> l{V(0, 0), V(2, 0), V(2, 0), V(4, 0), V(4, 1), V(1, 1), V(1, 3), V(0, 3), V(0, 1.5), V(0, 0)};
  const double area_before = polygon_signed_area(l);
  const PolygonCleanup c = clean_polygon(l);
  EXPECT_EQ(c.repeated, 1u);
  EXPECT_TRUE(c.closing);
  EXPECT_EQ(c.collinear, 2u);  // (2, 0) and (0, 1.5)
  EXPECT_EQ(l, (std::vector<V>{V(0, 0), V(4, 0), V(4, 1), V(1, 1), V(1, 3), V(0, 3)}));
  EXPECT_DOUBLE_EQ(polygon_signed_area(l), area_before);
  EXPECT_TRUE(polygon_is_simple(l));

  // A clean polygon is left alone; within the tolerance counts as equal.
  std::vector<V> square{V(0, 0), V(1, 0), V(1, 1), V(0, 1)};
  EXPECT_FALSE(clean_polygon(square).any());
  std::vector<V> nearly{V(0, 0), V(1, 0), V(1, 1), V(0, 1), V(0, 0.5e-6)};
  EXPECT_TRUE(clean_polygon(nearly).closing);
  EXPECT_EQ(nearly.size(), 4u);

  // A bow tie and a spike (the boundary turning back on its line) are not
  // straight runs: they stay, for polygon_is_simple to reject.
  std::vector<V> bow_tie{V(0, 0), V(1, 1), V(1, 0), V(0, 1)};
  EXPECT_FALSE(clean_polygon(bow_tie).any());
  EXPECT_FALSE(polygon_is_simple(bow_tie));
  std::vector<V> spike{V(0, 0), V(3, 0), V(2, 0), V(2, 2), V(0, 2)};
  EXPECT_FALSE(clean_polygon(spike).any());
  EXPECT_FALSE(polygon_is_simple(spike));
}

TEST(Triangulate, CoversConcavePolygonsExactly) {
  const std::vector<V> u{V(0, 0), V(3, 0), V(3, 3), V(2, 3), V(2, 1), V(1, 1), V(1, 3), V(0, 3)};
  for (const auto& poly : {u, std::vector<V>(u.rbegin(), u.rend())}) {
    const auto tris = triangulate(poly);
    EXPECT_EQ(tris.size(), poly.size() - 2);
    double area = 0.0;
    for (const auto& t : tris) {
      const double a = 0.5 * cross(t[1] - t[0], t[2] - t[0]);
      EXPECT_GT(a, 0.0);  // counter-clockwise, non-degenerate
      area += a;
    }
    EXPECT_NEAR(area, std::abs(polygon_signed_area(poly)), 1e-12);
  }
}
