#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "parkstack/core/pose.hpp"
#include "parkstack/core/random.hpp"
#include "parkstack/planner/y_index.hpp"

using namespace parkstack;
using V = Eigen::Vector2d;

namespace {
std::int32_t brute_nearest(const std::vector<V>& pts, const V& q) {
  std::int32_t best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double d2 = (pts[i] - q).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = static_cast<std::int32_t>(i);
    }
  }
  return best;
}
}  // namespace

TEST(YBucketIndex, EmptyIndexHasNoNearest) {
  const planner::YBucketIndex index(0, 10, 0.5);
  EXPECT_EQ(index.nearest({1, 1}), -1);
}

TEST(YBucketIndex, ExactlyTheBruteForceNearestOn100kQueries) {
  core::Rng rng(5);
  int queries = 0;
  // Several densities and steps, queries inside and outside the bounds.
  for (const auto& [count, step] : {std::pair{10, 0.5}, std::pair{1000, 0.5}, std::pair{5000, 0.1}, std::pair{300, 2.0}}) {
    planner::YBucketIndex index(-5, 5, step);
    std::vector<V> pts;
    for (int i = 0; i < count; ++i) {
      pts.emplace_back(rng.uniform(-30, 30), rng.uniform(-5, 5));
      index.add(static_cast<std::int32_t>(i), pts.back());
    }
    for (int q = 0; q < 25000; ++q, ++queries) {
      const V query(rng.uniform(-35, 35), rng.uniform(-7, 7));
      const std::int32_t got = index.nearest(query);
      const std::int32_t want = brute_nearest(pts, query);
      ASSERT_EQ(got, want) << "query " << query.transpose();
    }
  }
  EXPECT_EQ(queries, 100000);
}

// Points on a lattice, many of them twice, and queries between them: ties, which
// go to the smallest id as the brute-force scan's strict comparison takes them.
TEST(YBucketIndex, TiesGoToTheSmallestIdAsTheBruteForceNearest) {
  core::Rng rng(6);
  planner::YBucketIndex index(-5, 5, 0.5);
  std::vector<V> pts;
  for (int i = 0; i < 2000; ++i) {
    pts.emplace_back(std::round(rng.uniform(-20, 20)), 0.5 * std::round(rng.uniform(-10, 10)));
    index.add(static_cast<std::int32_t>(i), pts.back());
  }
  int tied = 0;
  for (int q = 0; q < 20000; ++q) {
    const V query(0.5 * std::round(rng.uniform(-44, 44)), 0.25 * std::round(rng.uniform(-24, 24)));
    const std::int32_t want = brute_nearest(pts, query);
    ASSERT_EQ(index.nearest(query), want) << "query " << query.transpose();
    const double d2 = (pts[static_cast<std::size_t>(want)] - query).squaredNorm();
    tied += std::count_if(pts.begin(), pts.end(), [&](const V& p) { return (p - query).squaredNorm() == d2; }) > 1;
  }
  EXPECT_GT(tied, 5000);  // most queries have ties to break
}

TEST(YBucketIndex, WithinReturnsExactlyTheBall) {
  core::Rng rng(6);
  planner::YBucketIndex index(0, 10, 0.5);
  std::vector<V> pts;
  for (int i = 0; i < 2000; ++i) {
    pts.emplace_back(rng.uniform(0, 20), rng.uniform(0, 10));
    index.add(static_cast<std::int32_t>(i), pts.back());
  }
  for (int q = 0; q < 500; ++q) {
    const V query(rng.uniform(0, 20), rng.uniform(0, 10));
    const double r = rng.uniform(0.01, 3.0);
    std::vector<std::int32_t> got;
    index.within(query, r, got);
    std::sort(got.begin(), got.end());
    std::vector<std::int32_t> want;
    for (std::size_t i = 0; i < pts.size(); ++i)
      if ((pts[i] - query).squaredNorm() <= r * r) want.push_back(static_cast<std::int32_t>(i));
    EXPECT_EQ(got, want);
  }
}

TEST(YBucketIndex, FirstWithinIsTheFirstOfWithinThatIsAccepted) {
  // same_node's early exit must return what scanning within() in order would.
  core::Rng rng(7);
  planner::YBucketIndex index(0, 10, 0.5);
  for (int i = 0; i < 2000; ++i) index.add(static_cast<std::int32_t>(i), V(rng.uniform(0, 20), rng.uniform(0, 10)));
  int found = 0;
  for (int q = 0; q < 500; ++q) {
    const V query(rng.uniform(0, 20), rng.uniform(0, 10));
    const double r = rng.uniform(0.01, 1.5);
    const std::int32_t modulus = 2 + q % 5;  // accept ids divisible by it
    const auto accept = [&](std::int32_t id) { return id % modulus == 0; };
    std::vector<std::int32_t> all;
    index.within(query, r, all);
    const auto it = std::find_if(all.begin(), all.end(), accept);
    const std::int32_t want = it == all.end() ? -1 : *it;
    EXPECT_EQ(index.first_within(query, r, accept), want);
    found += want >= 0;
  }
  EXPECT_GT(found, 100);
  EXPECT_LT(found, 500);
}

TEST(YBucketIndex, WithinByHeadingAndPositionIsWithinLessTheNodesLeftOut) {
  // NearNodes' filter: the ids of within() whose position and heading are kept, in within()'s order.
  core::Rng rng(8);
  planner::YBucketIndex index(0, 10, 0.5);
  std::vector<double> headings;
  std::vector<V> positions;
  for (int i = 0; i < 2000; ++i) {
    headings.push_back(rng.uniform(-3.14, 3.14));
    positions.emplace_back(rng.uniform(0, 20), rng.uniform(0, 10));
    index.add(static_cast<std::int32_t>(i), positions.back(), headings.back());
  }
  std::size_t kept = 0, all_count = 0;
  for (int q = 0; q < 500; ++q) {
    const V query(rng.uniform(0, 20), rng.uniform(0, 10));
    const double r = rng.uniform(0.01, 3.0), heading = rng.uniform(-3.14, 3.14);
    const auto keep_heading = [&](double h) { return core::heading_difference(h, heading) < 0.5; };
    std::vector<std::int32_t> all, want, got;
    index.within(query, r, all);
    for (const std::int32_t id : all)
      if (keep_heading(headings[static_cast<std::size_t>(id)]) && positions[static_cast<std::size_t>(id)].x() < 10.0)
        want.push_back(id);
    index.within(query, r, [&](const V& p, double h) { return keep_heading(h) && p.x() < 10.0; }, got);
    ASSERT_EQ(got, want) << "query " << query.transpose();
    kept += got.size();
    all_count += all.size();
  }
  EXPECT_GT(kept, 0U);
  EXPECT_LT(kept, all_count / 2);  // the filter left most out: it was asked
}
