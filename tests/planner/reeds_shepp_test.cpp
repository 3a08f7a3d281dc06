#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <numbers>

#include "parkstack/core/random.hpp"
#include "parkstack/planner/dubins.hpp"
#include "parkstack/planner/reeds_shepp.hpp"

using namespace parkstack;
using planner::ReedsShepp;

namespace {
core::Pose random_pose(core::Rng& rng) {
  return {rng.uniform(-15, 15), rng.uniform(-15, 15), rng.uniform(-std::numbers::pi, std::numbers::pi)};
}
}  // namespace

TEST(ReedsShepp, StraightAheadAndBehindAreTheirDistance) {
  const ReedsShepp rs(10.82);
  EXPECT_NEAR(rs.distance({0, 0, 0}, {7, 0, 0}), 7.0, 1e-9);
  const auto back = rs.solve({0, 0, 0}, {-3, 0, 0});
  EXPECT_NEAR(back.length_m, 3.0, 1e-9);
  ASSERT_EQ(back.segment_count, 1);
  EXPECT_LT(back.segments[0].length_m, 0.0);  // reverse
}

TEST(ReedsShepp, QuarterTurnIsAQuarterCircleInMetres) {
  const double rho = 5.0;
  const ReedsShepp rs(rho);
  EXPECT_NEAR(rs.distance({0, 0, 0}, {rho, rho, std::numbers::pi / 2}), rho * std::numbers::pi / 2, 1e-9);
}

TEST(ReedsShepp, SampledPathEndsAtTheTargetAndStepsAreBounded) {
  core::Rng rng(1);
  const ReedsShepp rs(10.82);
  for (int i = 0; i < 2000; ++i) {
    const core::Pose a = random_pose(rng), b = random_pose(rng);
    const auto path = rs.solve(a, b);
    double sum = 0.0;
    for (int k = 0; k < path.segment_count; ++k) sum += std::abs(path.segments[static_cast<std::size_t>(k)].length_m);
    EXPECT_NEAR(sum, path.length_m, 1e-9);
    std::vector<core::PathPoint> pts;
    rs.sample(a, path, 0.1, pts);
    ASSERT_FALSE(pts.empty());
    EXPECT_EQ(pts.front().pose, a);
    EXPECT_NEAR(pts.back().pose.x, b.x, 1e-6);
    EXPECT_NEAR(pts.back().pose.y, b.y, 1e-6);
    EXPECT_NEAR(core::heading_difference(pts.back().pose.heading, b.heading), 0.0, 1e-6);
    for (std::size_t k = 1; k < pts.size(); ++k) EXPECT_LE(core::distance(pts[k - 1].pose, pts[k].pose), 0.1 + 1e-9);
    const auto end = rs.pose_at(a, path, path.length_m);
    EXPECT_NEAR(end.x, b.x, 1e-6);
    EXPECT_NEAR(end.y, b.y, 1e-6);
  }
}

TEST(ReedsShepp, LowerBoundNeverExceedsTheDistanceAndDistanceIsSymmetric) {
  core::Rng rng(2);
  const ReedsShepp rs(3.3);
  for (int i = 0; i < 5000; ++i) {
    const core::Pose a = random_pose(rng), b = random_pose(rng);
    const double d = rs.distance(a, b);
    EXPECT_LE(rs.lower_bound(a, b), d + 1e-9);
    EXPECT_NEAR(d, rs.distance(b, a), 1e-6);
  }
}

TEST(ReedsShepp, LowerBoundIsExactOnAnArcAndNeverAboveOmplsDistance) {
  // On a single arc the sideways term is the arc's own length; against OMPL's
  // solver (independent of ours) the bound never exceeds the distance, at two radii.
  for (const double rho : {3.3, 10.82}) {
    const ReedsShepp ours(rho), ompl(rho, planner::RsSolver::ompl);
    for (const double turn : {0.1, 0.7, 1.5}) {
      const core::Pose a{1.0, 2.0, 0.3};
      const core::Pose b = planner::advance(a, planner::RsSegment::Kind::left, rho * turn, rho);
      EXPECT_NEAR(ours.lower_bound(a, b), rho * turn, 1e-9) << rho << " " << turn;
    }
    core::Rng rng(11);
    int tighter = 0;
    for (int i = 0; i < 20000; ++i) {
      const core::Pose a = random_pose(rng);
      core::Pose b = random_pose(rng);
      if (i % 2 == 0) b = {a.x + rng.uniform(-1.0, 1.0), a.y + rng.uniform(-1.0, 1.0), a.heading + rng.uniform(-0.3, 0.3)};
      const double bound = ours.lower_bound(a, b), d = ompl.distance(a, b);
      ASSERT_LE(bound, d * (1.0 + 1e-12) + 1e-12) << i;
      tighter += bound > std::max(core::distance(a, b), rho * core::heading_difference(a.heading, b.heading)) + 1e-9;
    }
    EXPECT_GT(tighter, 5000) << rho;  // the sideways term pays on near pairs
  }
}

TEST(ReedsShepp, AnOffsetPastOffsetReachingPutsTheBoundAtLeastThere) {
  // NearNodes leaves a node out when b lies this far from a's line of heading (or a
  // from b's): then lower_bound(a, b) >= r as worked out, also a hair past the offset
  // and past a quarter turn. Below the offset, by a hair, the sideways term alone does
  // not reach r: the offset is no looser than it must be.
  for (const double rho : {3.3, 10.82}) {
    const ReedsShepp rs(rho);
    core::Rng rng(12);
    int close_calls = 0;
    for (int i = 0; i < 100'000; ++i) {
      const double r = i % 10 == 0 ? rng.uniform(0.5 * std::numbers::pi * rho, 3.0 * rho) : rng.uniform(0.01, 1.5 * rho);
      const double offset_m = rs.offset_reaching(r);
      const core::Pose a{rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0), rng.uniform(-3.2, 3.2)};
      // b ahead of a by any amount, sideways by the offset times 1 + up to 1e-6, either side.
      const double ahead = rng.uniform(-0.5 * r, 0.5 * r), side = offset_m * (1.0 + 1e-6 * rng.uniform(0.0, 1.0));
      const double sign = i % 2 == 0 ? 1.0 : -1.0;
      const core::Pose b{a.x + ahead * std::cos(a.heading) - sign * side * std::sin(a.heading),
                         a.y + ahead * std::sin(a.heading) + sign * side * std::cos(a.heading),
                         a.heading + rng.uniform(-0.05, 0.05)};
      ASSERT_GE(rs.lower_bound(b, a), r) << "rho " << rho << ", r " << r << ", offset " << offset_m;
      close_calls += side < offset_m * (1.0 + 1e-7) ? 1 : 0;
    }
    EXPECT_GT(close_calls, 5000) << rho;  // many within 1e-7 of the offset
    // Just under the unwidened offset, on the acos branch: the term stays under r.
    const double r = 0.5 * rho, under_m = rho * (1.0 - std::cos(r / rho)) * (1.0 - 1e-6);
    const core::Pose a{0.0, 0.0, 0.0}, b{0.0, under_m, 0.0};
    EXPECT_LT(rs.lower_bound(b, a), r) << rho;
  }
}

TEST(ReedsShepp, TheSolvesGivenTheStartsCosAndSinAreTheSamePaths) {
  core::Rng rng(13);
  const ReedsShepp rs(10.82);
  for (int i = 0; i < 20'000; ++i) {
    const core::Pose a = random_pose(rng), b = random_pose(rng);
    const planner::RsPath p = rs.solve(a, b), q = rs.solve(planner::PoseTrig(a), b);
    ASSERT_EQ(p.segment_count, q.segment_count) << i;
    ASSERT_EQ(p.length_m, q.length_m) << i;
    for (int k = 0; k < p.segment_count; ++k) {
      ASSERT_EQ(p.segments[static_cast<std::size_t>(k)].kind, q.segments[static_cast<std::size_t>(k)].kind);
      ASSERT_EQ(p.segments[static_cast<std::size_t>(k)].length_m, q.segments[static_cast<std::size_t>(k)].length_m);
    }
    const double bound = rng.uniform(0.0, 30.0);
    ASSERT_EQ(rs.solve_below(a, b, bound).length_m, rs.solve_below(planner::PoseTrig(a), b, bound).length_m) << i;
  }
}

TEST(ReedsShepp, SubPathsJoinUpExactly) {
  core::Rng rng(3);
  const ReedsShepp rs(10.82);
  for (int i = 0; i < 500; ++i) {
    const core::Pose a = random_pose(rng), b = random_pose(rng);
    const auto path = rs.solve(a, b);
    const double cut = rng.uniform(0.0, path.length_m);
    const auto first = planner::sub_path(path, 0.0, cut);
    const auto second = planner::sub_path(path, cut, path.length_m);
    const core::Pose mid = rs.pose_at(a, first, first.length_m);
    const core::Pose end = rs.pose_at(mid, second, second.length_m);
    EXPECT_NEAR(end.x, b.x, 1e-6);
    EXPECT_NEAR(end.y, b.y, 1e-6);
    EXPECT_NEAR(first.length_m + second.length_m, path.length_m, 1e-9);
  }
}

TEST(ReedsShepp, CuspsCarryBothDirections) {
  const ReedsShepp rs(5.0);
  // Sideways by 1 m: needs at least one change of direction.
  const auto path = rs.solve({0, 0, 0}, {0, 1, 0});
  ASSERT_FALSE(planner::cusp_arc_lengths(path).empty());
  std::vector<core::PathPoint> pts;
  rs.sample({0, 0, 0}, path, 0.05, pts);
  int cusps = 0;
  for (std::size_t k = 1; k < pts.size(); ++k)
    if (pts[k].direction != pts[k - 1].direction) {
      ++cusps;
      EXPECT_EQ(pts[k].pose, pts[k - 1].pose);  // the cusp pose, once in each direction
    }
  EXPECT_EQ(cusps, static_cast<int>(planner::cusp_arc_lengths(path).size()));
}

// Our Dubins lengths against OMPL's DubinsStateSpace on random pairs, and
// never shorter than Reeds-Shepp's (which may also reverse).
TEST(Dubins, EqualsOmplAndIsNeverShorterThanReedsShepp) {
  core::Rng rng(17);
  const double rho = 5.0;
  const planner::ReedsShepp rs(rho);
  for (int i = 0; i < 20000; ++i) {
    const core::Pose a{rng.uniform(-20.0, 20.0), rng.uniform(-20.0, 20.0), rng.uniform(-4.0, 4.0)};
    const core::Pose b = i % 10 == 0 ? core::Pose{a.x + rng.uniform(-0.5, 0.5), a.y, a.heading + rng.uniform(-0.2, 0.2)}
                                     : core::Pose{rng.uniform(-20.0, 20.0), rng.uniform(-20.0, 20.0), rng.uniform(-4.0, 4.0)};
    const double ours = planner::dubins_length(a, b, rho);
    ASSERT_NEAR(ours, planner::dubins_length_ompl(a, b, rho), 1e-6 * std::max(1.0, ours)) << i;
    ASSERT_GE(ours, rs.distance(a, b) - 1e-9) << i;
  }
  // By hand: straight ahead is its distance; a goal 10 m behind, facing the same way,
  // needs a turn round (at least a full circle's half twice).
  EXPECT_NEAR(planner::dubins_length({0, 0, 0}, {7, 0, 0}, rho), 7.0, 1e-12);
  EXPECT_GT(planner::dubins_length({0, 0, 0}, {-10, 0, 0}, rho), 10.0 + 2.0 * std::numbers::pi * rho * 0.5);
}
