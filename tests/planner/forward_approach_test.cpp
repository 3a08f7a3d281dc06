// The forward approach (planner/src/forward_approach.hpp): in the quality mode a
// reverse stretch longer than long_reverse_m stays only where a forward-only
// search finds no way to where its last long_reverse_m begin. TPCAP Case10's
// goal is behind the start (26 m reversed without it) and a forward way exists;
// for Case20's 25 m reverse none was found within 1,000,000 expansions
// (docs/closed_loop.md, "Was the long reverse needed?"). Before the stretches, the
// whole route in one gear: Case11 nose first, Case17 in one reverse.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "parkstack/planner/quality_mode.hpp"
#include "planner_test_util.hpp"

using namespace parkstack;

namespace {

planner::PlannerOptions quality(std::uint64_t seed) {
  planner::PlannerOptions o;
  planner::apply_quality_mode(o);
  o.seed = seed;
  o.max_iterations = 1000000;
  o.time_budget_s = 300.0;  // the counts decide, not the load
  return o;
}

double longest_reverse_m(const core::Path& path) {
  const std::vector<double> s = planner::reverse_stretches_m(path);
  return s.empty() ? 0.0 : *std::max_element(s.begin(), s.end());
}

core::Scenario tpcap(const std::string& name) { return scenarios::load(kScenarioDir / ("tpcap/" + name + ".csv")); }

}  // namespace

TEST(ForwardApproach, ReplacesALongReverseWhereAForwardWayExists) {
  const core::Scenario s = tpcap("Case10");
  for (std::uint64_t seed : {1u, 2u}) {
    const std::string what = "Case10 seed " + std::to_string(seed);
    planner::PlannerOptions without = quality(seed);
    without.long_reverse_penalty = 0.0;
    const auto reversing = planner::plan(s, without);
    ASSERT_EQ(reversing.status, planner::PlanStatus::found) << what;
    EXPECT_GT(longest_reverse_m(reversing.path), 20.0) << what;  // the case this is for

    const planner::PlannerOptions with = quality(seed);
    const auto r = planner::plan(s, with);
    ASSERT_EQ(r.status, planner::PlanStatus::found) << what;
    expect_valid_path(s, r.path, what);
    // Sampled chords are a hair shorter than the arcs the planner measures.
    EXPECT_LE(longest_reverse_m(r.path), with.long_reverse_m + 1e-6) << what;
    // Kept because it is cheaper with the long reverse charged, though it is longer.
    const planner::ManoeuvreCost charged = with.manoeuvre_cost_with_long_reverse();
    EXPECT_LT(*planner::manoeuvre_cost_m(r, charged), *planner::manoeuvre_cost_m(reversing, charged)) << what;
    EXPECT_GT(*r.cost_m, *reversing.cost_m) << what;
    // The result's fields agree with its path.
    EXPECT_EQ(r.cusps, r.path.cusp_count()) << what;
    EXPECT_NEAR(*r.cost_m, r.path.length(), 1e-2) << what;
    EXPECT_EQ(r.waypoints.front(), s.init) << what;
    EXPECT_GT(r.stats.iterations, reversing.stats.iterations) << what;  // the search's work is counted
  }
}

TEST(ForwardApproach, KeepsAReverseWithNoForwardWayAndIsDeterministic) {
  const core::Scenario s = tpcap("Case20");
  planner::PlannerOptions without = quality(1);
  without.long_reverse_penalty = 0.0;
  const auto reversing = planner::plan(s, without);
  const auto a = planner::plan(s, quality(1));
  const auto b = planner::plan(s, quality(1));
  ASSERT_EQ(a.status, planner::PlanStatus::found);
  EXPECT_GT(longest_reverse_m(a.path), 20.0);
  // No forward way: the path is the one planned without the charge, pose for pose.
  ASSERT_EQ(a.path.points.size(), reversing.path.points.size());
  for (std::size_t i = 0; i < a.path.points.size(); ++i) ASSERT_EQ(a.path.points[i].pose, reversing.path.points[i].pose);
  ASSERT_EQ(a.path.points.size(), b.path.points.size());
  for (std::size_t i = 0; i < a.path.points.size(); ++i) ASSERT_EQ(a.path.points[i].pose, b.path.points[i].pose);
  EXPECT_EQ(a.stats.iterations, b.stats.iterations);
}

TEST(ForwardApproach, IsOffInThePapersMode) {
  // The paper's cost is the length alone: parallel_no_obstacle_far keeps its 13 m reverse into the slot.
  const core::Scenario s = scenarios::load(kScenarioDir / "paper/parallel_no_obstacle_far.json");
  planner::PlannerOptions o;
  EXPECT_EQ(o.long_reverse_penalty, 0.0);
  o.max_iterations = 50000;
  o.time_budget_s = 300.0;
  const auto r = planner::plan(s, o);
  ASSERT_EQ(r.status, planner::PlanStatus::found);
  EXPECT_GT(longest_reverse_m(r.path), o.long_reverse_m);
}

TEST(ForwardApproach, ItsForwardWayIsPolishedOutOfTheLatticesZigzags) {
  // TPCAP Case12 (its goal behind the start): the forward way is most of the path. As
  // searched, its lattice path changes curvature every few metres, and the car slows
  // for every change; polished with joins that stay forward, a handful remain.
  const core::Scenario s = scenarios::load(kScenarioDir / "tpcap_benchmark/Case12.csv");
  auto changes_of_curvature = [](const core::Path& path) {
    int n = 0;
    for (std::size_t i = 1; i < path.points.size(); ++i)
      n += std::abs(path.points[i].curvature - path.points[i - 1].curvature) > 1e-9;
    return n;
  };
  planner::PlannerOptions raw = quality(1);
  raw.polish_tries = 0;  // neither the path nor its forward way polished
  const auto searched = planner::plan(s, raw);
  const planner::PlannerOptions with = quality(1);
  const auto polished = planner::plan(s, with);
  ASSERT_EQ(searched.status, planner::PlanStatus::found);
  ASSERT_EQ(polished.status, planner::PlanStatus::found);
  expect_valid_path(s, polished.path, "Case12");
  // Both replaced the 23 m reverse by a forward way; the polish kept it forward.
  EXPECT_LE(longest_reverse_m(searched.path), with.long_reverse_m + 1e-6);
  EXPECT_LE(longest_reverse_m(polished.path), with.long_reverse_m + 1e-6);
  EXPECT_EQ(polished.cusps, searched.cusps);
  EXPECT_LE(2 * changes_of_curvature(polished.path), changes_of_curvature(searched.path))
      << changes_of_curvature(polished.path) << " against " << changes_of_curvature(searched.path);
  EXPECT_LE(*polished.cost_m, *searched.cost_m + 1e-9);  // and here no longer
}

TEST(ForwardApproach, DrivesTheWholeRouteInOneGearWhereThatIsCheaper) {
  // TPCAP Case11's bay can be entered nose first in one forward way (42.2 m, the best-known
  // table: experiments/manoeuvre/best_known_moves.json), which the quality mode's tree,
  // refining a path with changes of gear, does not reach. Case17's slot beside the start
  // takes one reverse of 8.5 m: the Dijkstra optimisation finds it, so it is asked of the
  // paper's first path unoptimised, which changes gear on seeds 1 and 3.
  auto bench_case = [](const std::string& name) {
    return scenarios::load(kScenarioDir / ("tpcap_benchmark/" + name + ".csv"));
  };
  planner::PlannerOptions unoptimised;
  unoptimised.opt = planner::Optimization::none;
  unoptimised.max_iterations = 100000;
  unoptimised.time_budget_s = 300.0;
  unoptimised.cusp_penalty_m = 2.0;
  unoptimised.reverse_factor = 2.0;
  unoptimised.long_reverse_penalty = 8.0;
  struct Case {
    std::string name;
    planner::PlannerOptions options;
    core::Direction gear;
  };
  planner::PlannerOptions unoptimised_3 = unoptimised;
  unoptimised_3.seed = 3;
  for (const Case& c : {Case{"Case11", quality(1), core::Direction::forward},
                        Case{"Case17", unoptimised, core::Direction::reverse},
                        Case{"Case17", unoptimised_3, core::Direction::reverse}}) {
    const std::string what = c.name + " seed " + std::to_string(c.options.seed);
    const core::Scenario s = bench_case(c.name);
    planner::PlannerOptions without = c.options;
    without.long_reverse_penalty = 0.0;  // neither the forward approach nor the one-gear ways
    const auto refined = planner::plan(s, without);
    const auto r = planner::plan(s, c.options);
    ASSERT_EQ(refined.status, planner::PlanStatus::found) << what;
    ASSERT_EQ(r.status, planner::PlanStatus::found) << what;
    expect_valid_path(s, r.path, what);
    EXPECT_GT(refined.cusps, 0) << what;  // the case this is for
    EXPECT_EQ(r.cusps, 0) << what;
    EXPECT_EQ(r.path.points.front().pose, s.init) << what;
    for (const auto& p : r.path.points) ASSERT_EQ(p.direction, c.gear) << what;
    const planner::ManoeuvreCost charged = c.options.manoeuvre_cost_with_long_reverse();
    EXPECT_LT(*planner::manoeuvre_cost_m(r, charged), *planner::manoeuvre_cost_m(refined, charged)) << what;
  }
}
