// Our Reeds-Shepp solver against OMPL's (the oracle) on random pose pairs and
// across the singular cases, and against geometry: the path it returns must
// end at the target. The pair count is a compile-time setting: the unit
// suite runs a smaller count, the `long` suite (planner_long_tests) 10^6.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "parkstack/core/random.hpp"
#include "parkstack/planner/reeds_shepp.hpp"

#ifndef PARKSTACK_RS_ORACLE_PAIRS
#define PARKSTACK_RS_ORACLE_PAIRS 20000
#endif

using namespace parkstack;
using planner::ReedsShepp;
using planner::RsPath;
using planner::RsSolver;

namespace {

constexpr double kPi = std::numbers::pi;

// Lengths agree within 1e-9 relative (with a floor of 1e-12 m for zero-length paths).
bool same_length(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)) + 1e-12; }

// The word: each segment's kind and direction of travel.
std::string word(const RsPath& p) {
  std::string w;
  for (int i = 0; i < p.segment_count; ++i) {
    const auto& s = p.segments[static_cast<std::size_t>(i)];
    w += s.kind == planner::RsSegment::Kind::left ? 'L' : s.kind == planner::RsSegment::Kind::right ? 'R' : 'S';
    w += s.length_m < 0.0 ? '-' : '+';
  }
  return w;
}

// Where two words are exactly as short (e.g. L+R-L+ and R-L+R- on a family of
// poses, or S+ against L+S+R+ with segments of 1e-17), rounding picks one:
// both are optimal, so a different word of the same length is agreement.
struct Agreement {
  long pairs = 0;
  long other_word_same_length = 0;
};

// Compares both solvers on one pair; fails the test with the pair when they disagree.
void compare(const ReedsShepp& ours, const ReedsShepp& ompl, const core::Pose& a, const core::Pose& b,
             Agreement& agreement) {
  const RsPath mine = ours.solve(a, b), theirs = ompl.solve(a, b);
  ++agreement.pairs;
  const auto where = [&] {
    char buf[200];
    std::snprintf(buf, sizeof buf, "a=(%.17g, %.17g, %.17g) b=(%.17g, %.17g, %.17g)", a.x, a.y, a.heading, b.x, b.y,
                  b.heading);
    return std::string(buf);
  };
  ASSERT_TRUE(same_length(mine.length_m, theirs.length_m))
      << where() << ": ours " << mine.length_m << " (" << word(mine) << "), OMPL's " << theirs.length_m << " ("
      << word(theirs) << ")";
  if (word(mine) != word(theirs)) ++agreement.other_word_same_length;
  // The length-only answer is the same number, and the bounded one agrees with it on both sides.
  ASSERT_EQ(ours.distance(a, b), mine.length_m) << where();
  ASSERT_TRUE(same_length(ours.distance_below(a, b, mine.length_m * 1.01 + 1e-9), mine.length_m)) << where();
  // With the bound at the length itself nothing is shorter, but for rounding (a tie a few ulps apart).
  const double at_bound = ours.distance_below(a, b, mine.length_m);
  ASSERT_TRUE(at_bound == std::numeric_limits<double>::infinity() || same_length(at_bound, mine.length_m)) << where();
  // Geometry, independently of both solvers: driving the path from a ends at b.
  const core::Pose end = ours.pose_at(a, mine, mine.length_m);
  const double scale = std::max(1.0, mine.length_m);
  ASSERT_NEAR(end.x, b.x, 1e-9 * scale) << where();
  ASSERT_NEAR(end.y, b.y, 1e-9 * scale) << where();
  ASSERT_NEAR(core::heading_difference(end.heading, b.heading), 0.0, 1e-9 * scale) << where();
}

}  // namespace

TEST(RsOracle, OursEqualsOmplOnRandomPairs) {
  for (const double rho : {1.0, 5.2}) {
    const ReedsShepp ours(rho, RsSolver::ours), ompl(rho, RsSolver::ompl);
    core::Rng rng(20261213);
    Agreement agreement;
    for (long i = 0; i < PARKSTACK_RS_ORACLE_PAIRS / 2; ++i) {
      // Distances from a tenth of a radius to eight radii: where a parking planner asks.
      const double reach = rho * rng.uniform(0.1, 8.0);
      const core::Pose a{rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-kPi, kPi)};
      const double bearing = rng.uniform(-kPi, kPi);
      const core::Pose b{a.x + reach * std::cos(bearing), a.y + reach * std::sin(bearing), rng.uniform(-kPi, kPi)};
      ASSERT_NO_FATAL_FAILURE(compare(ours, ompl, a, b, agreement));
    }
    std::printf("rho %.1f: %ld pairs, equal lengths; %ld ties resolved to the other optimal word\n", rho,
                agreement.pairs, agreement.other_word_same_length);
  }
}

TEST(RsOracle, OursEqualsOmplInTheSingularCases) {
  const double rho = 5.0;
  const ReedsShepp ours(rho, RsSolver::ours), ompl(rho, RsSolver::ompl);
  Agreement agreement;
  std::vector<std::pair<core::Pose, core::Pose>> cases;
  const core::Pose origin{1.5, -2.0, 0.3};
  cases.push_back({origin, origin});  // the same pose
  for (const double heading : {0.0, kPi, -kPi, kPi / 2, -kPi / 2, 1e-12, kPi - 1e-12}) {
    cases.push_back({origin, {origin.x, origin.y, heading}});  // a turn on the spot
  }
  for (const double d : {1e-12, 1e-9, 1e-6, 1e-3, 1.0, 2.0 * rho, 4.0 * rho, 1e3, 1e6}) {
    for (const double sign : {1.0, -1.0}) {
      const double s = sign * d;
      // Collinear, same heading (ahead and behind), and sideways.
      cases.push_back({origin, {origin.x + s * std::cos(0.3), origin.y + s * std::sin(0.3), 0.3}});
      cases.push_back({origin, {origin.x - s * std::sin(0.3), origin.y + s * std::cos(0.3), 0.3}});
      // Opposite headings, collinear and sideways.
      cases.push_back({origin, {origin.x + s * std::cos(0.3), origin.y + s * std::sin(0.3), 0.3 + kPi}});
      cases.push_back({origin, {origin.x - s * std::sin(0.3), origin.y + s * std::cos(0.3), 0.3 - kPi}});
      // At exactly the turning circle's diameter and twice it, sideways.
      cases.push_back({{0, 0, 0}, {0.0, s > 0 ? 2 * rho : -2 * rho, kPi}});
      cases.push_back({{0, 0, 0}, {0.0, s > 0 ? 4 * rho : -4 * rho, 0.0}});
    }
  }
  for (const auto& [a, b] : cases) ASSERT_NO_FATAL_FAILURE(compare(ours, ompl, a, b, agreement));
}

TEST(RsOracle, ABoundNoPathBeatsGivesInfinityAndNeverHidesAShorterOne) {
  const ReedsShepp ours(5.0);
  core::Rng rng(7);
  for (int i = 0; i < 2000; ++i) {
    const core::Pose a{rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-kPi, kPi)};
    const core::Pose b{rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-kPi, kPi)};
    const double length = ours.distance(a, b);
    const double bound = length * rng.uniform(0.0, 2.0);
    const double below = ours.distance_below(a, b, bound);
    if (length < bound) {
      EXPECT_TRUE(same_length(below, length)) << below << " " << length;
    } else {
      EXPECT_EQ(below, std::numeric_limits<double>::infinity());
    }
  }
}

namespace {
int cusps_of(const RsPath& p) {
  int cusps = 0;
  for (int i = 1; i < p.segment_count; ++i)
    cusps += (p.segments[static_cast<std::size_t>(i)].length_m < 0.0) != (p.segments[static_cast<std::size_t>(i - 1)].length_m < 0.0);
  return cusps;
}
}  // namespace

// The cheapest word by length + penalty per cusp: the shortest with no penalty;
// it ends at the target; as the penalty grows its cusps never increase and its
// length never decreases (what minimisers of L + p c must do). Not every pair
// has a word without a cusp (the 48 words turn at most pi per arc), so a huge
// penalty takes out some cusps, not all.
TEST(RsOracle, TheCheapestWordTradesLengthForCuspsAsThePenaltyGrows) {
  const ReedsShepp ours(5.0);
  core::Rng rng(11);
  int traded = 0;
  for (int i = 0; i < 5000; ++i) {
    const core::Pose a{rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-kPi, kPi)};
    const core::Pose b{rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-kPi, kPi)};
    const RsPath shortest = ours.solve(a, b);
    ASSERT_EQ(ours.solve_cheapest(a, b, {}).length_m, shortest.length_m);
    RsPath last = shortest;
    for (double penalty : {0.5, 2.0, 10.0, 1e6}) {
      const RsPath p = ours.solve_cheapest(a, b, {penalty});
      ASSERT_LE(cusps_of(p), cusps_of(last)) << "penalty " << penalty;
      ASSERT_GE(p.length_m, last.length_m - 1e-9) << "penalty " << penalty;
      ASSERT_LE(p.length_m + penalty * cusps_of(p), shortest.length_m + penalty * cusps_of(shortest) + 1e-9);
      const core::Pose end = ours.pose_at(a, p, p.length_m);
      ASSERT_NEAR(end.x, b.x, 1e-8);
      ASSERT_NEAR(end.y, b.y, 1e-8);
      ASSERT_NEAR(core::heading_difference(end.heading, b.heading), 0.0, 1e-8);
      last = p;
    }
    traded += cusps_of(last) < cusps_of(shortest);
  }
  EXPECT_GT(traded, 500);  // a penalty changes the word often enough for this to test something
}

// The same for a reverse factor: as it grows the reverse metres never increase and
// the length never decreases; the word still ends at the target, and is never dearer
// by that cost than the shortest.
TEST(RsOracle, TheCheapestWordTradesLengthForReversingAsTheFactorGrows) {
  const ReedsShepp ours(5.0);
  core::Rng rng(12);
  auto reverse_of = [](const RsPath& p) {
    double r = 0.0;
    for (int k = 0; k < p.segment_count; ++k) r += p.segments[k].length_m < 0.0 ? -p.segments[k].length_m : 0.0;
    return r;
  };
  int traded = 0;
  for (int i = 0; i < 5000; ++i) {
    const core::Pose a{rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-kPi, kPi)};
    const core::Pose b{rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-kPi, kPi)};
    const RsPath shortest = ours.solve(a, b);
    ASSERT_EQ(ours.solve_cheapest(a, b, {0.0, 1.0}).length_m, shortest.length_m);
    RsPath last = shortest;
    for (double factor : {1.5, 2.0, 5.0, 1e6}) {
      const RsPath p = ours.solve_cheapest(a, b, {0.0, factor});
      ASSERT_LE(reverse_of(p), reverse_of(last) + 1e-9) << "factor " << factor;
      ASSERT_GE(p.length_m, last.length_m - 1e-9) << "factor " << factor;
      ASSERT_LE(p.length_m + (factor - 1) * reverse_of(p), shortest.length_m + (factor - 1) * reverse_of(shortest) + 1e-9);
      const core::Pose end = ours.pose_at(a, p, p.length_m);
      ASSERT_NEAR(end.x, b.x, 1e-8);
      ASSERT_NEAR(end.y, b.y, 1e-8);
      ASSERT_NEAR(core::heading_difference(end.heading, b.heading), 0.0, 1e-8);
      last = p;
    }
    traded += reverse_of(last) < reverse_of(shortest) - 1e-9;
  }
  EXPECT_GT(traded, 500);
}
