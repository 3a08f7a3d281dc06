// OccupiedCells against a linear scan, as OMPL tests each nearest-neighbour
// structure: it may say "maybe" where no point is near, never "none" where one is.
#include <gtest/gtest.h>

#include <vector>

#include "occupied_cells.hpp"
#include "parkstack/core/random.hpp"

using namespace parkstack;
using V = Eigen::Vector2d;

namespace {
bool any_within(const std::vector<V>& pts, const V& q, double r) {
  for (const V& p : pts)
    if ((p - q).squaredNorm() <= r * r) return true;
  return false;
}
}  // namespace

TEST(OccupiedCells, NeverMissesAPointWithinTheRadiusOn100kQueries) {
  core::Rng rng(9);
  const core::Bounds bounds{-3.0, 17.0, -4.0, 6.0};
  for (const double r : {0.05, 0.3}) {
    planner::detail::OccupiedCells cells(bounds, r);
    std::vector<V> pts;
    for (int i = 0; i < 3000; ++i) {
      pts.push_back({rng.uniform(bounds.x_min, bounds.x_max), rng.uniform(bounds.y_min, bounds.y_max)});
      cells.add(pts.back());
    }
    int near = 0, far_said_none = 0, far = 0;  // far: the queries anywhere with no point near
    for (int k = 0; k < 50'000; ++k) {
      // Half the queries at about r from a point (on the ball's rim, either side of
      // it by a hair), half anywhere, some off the bounds.
      V q;
      if (k % 2 == 0) {
        const V& p = pts[static_cast<std::size_t>(k / 2) % pts.size()];
        const double angle = rng.uniform(-3.2, 3.2), d = r * (1.0 + 1e-12 * rng.uniform(-1.0, 1.0));
        q = p + d * V{std::cos(angle), std::sin(angle)};
      } else {
        q = {rng.uniform(bounds.x_min - 1.0, bounds.x_max + 1.0), rng.uniform(bounds.y_min - 1.0, bounds.y_max + 1.0)};
      }
      if (any_within(pts, q, r)) {
        ++near;
        ASSERT_TRUE(cells.maybe_within(q)) << "r " << r << ", query " << q.transpose();
      } else if (k % 2 == 1) {
        ++far;
        far_said_none += cells.maybe_within(q) ? 0 : 1;
      }
    }
    EXPECT_GT(near, 10'000) << r;  // about half the rim's queries, and a few of the others
    // What it is for: at r = 0.05 m, with a point in about one cell of seven, most
    // queries anywhere are told "none" (a 2 x 2 block is empty about half the time).
    if (r == 0.05) {
      EXPECT_GT(far_said_none, 2 * far / 5) << far_said_none << " of " << far;
    }
  }
}

TEST(OccupiedCells, AFarPointIsNotNearAndTheCellsWidenForHugeBounds) {
  // Bounds of 10 km x 10 km: the grid stays within its 2^24 cells, still never missing.
  planner::detail::OccupiedCells cells({0.0, 1e4, 0.0, 1e4}, 0.05);
  EXPECT_FALSE(cells.maybe_within({5000.0, 5000.0}));
  cells.add({5000.0, 5000.0});
  EXPECT_TRUE(cells.maybe_within({5000.04, 5000.0}));
  EXPECT_TRUE(cells.maybe_within({5000.0, 4999.96}));
  EXPECT_FALSE(cells.maybe_within({5100.0, 5000.0}));
}
