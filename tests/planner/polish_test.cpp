// The waypoint polish: never costlier, never colliding, its ends kept, the
// same answer for a seed; and measured against truths that need no planner:
// no path is shorter than the RS distance between its ends, and where one RS
// word joins the ends without a cusp a huge cusp penalty finds a path without one.
#include <gtest/gtest.h>

#include <string>

#include "parkstack/planner/optimize.hpp"
#include "planner_test_util.hpp"

using namespace parkstack;

namespace {

core::Scenario open_field() {
  core::Scenario s;
  s.car.min_turning_radius = 5.0;
  s.bounds = {-60, 60, -60, 60};
  s.init = {0, 0, 0};
  s.goal = {20, 3, 0.5};
  return s;
}

// init -> each detour pose -> goal, every piece the shortest RS path.
planner::PiecewisePath through(const core::Scenario& s, planner::MotionChecker& motion,
                               const std::vector<core::Pose>& detours) {
  planner::PiecewisePath path;
  core::Pose from = s.init;
  for (const core::Pose& via : detours) {
    path.push_back({from, motion.solve(from, via)});
    from = via;
  }
  path.push_back({from, motion.solve(from, s.goal)});
  return path;
}

}  // namespace

TEST(Polish, NeverCostlierNeverCollidingAndTheSameForASeed) {
  int improved = 0, runs = 0;
  for (const char* name : {"paper/parallel_circle_2.json", "examples/alley_turnaround.json", "tpcap/Case1.csv",
                           "tpcap/Case9.csv", "tpcap_benchmark/Case17.csv"}) {
    const core::Scenario s = scenarios::load(kScenarioDir / name);
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      planner::PlannerOptions o;
      o.seed = seed;
      o.max_iterations = 20000;
      o.time_budget_s = 300.0;  // the iteration budget decides, not the load
      o.cusp_penalty_m = 2.0;
      const auto plain = planner::plan(s, o);
      if (plain.status != planner::PlanStatus::found) continue;
      o.polish_tries = 2000;
      const auto polished = planner::plan(s, o);
      const std::string what = std::string(name) + " seed " + std::to_string(seed);
      ASSERT_EQ(polished.status, planner::PlanStatus::found) << what;
      ++runs;
      const double before = *planner::manoeuvre_cost_m(plain, {2.0}), after = *planner::manoeuvre_cost_m(polished, {2.0});
      EXPECT_LE(after, before + 1e-9) << what;
      improved += after < before - 1e-6;
      expect_valid_path(s, polished.path, what);
      // The same end, to rounding (the path is driven along other pieces to it).
      const core::Pose end = polished.path.points.back().pose, plain_end = plain.path.points.back().pose;
      EXPECT_NEAR(end.x, plain_end.x, 1e-9) << what;
      EXPECT_NEAR(end.y, plain_end.y, 1e-9) << what;
      EXPECT_NEAR(core::heading_difference(end.heading, plain_end.heading), 0.0, 1e-9) << what;
      const auto again = planner::plan(s, o);
      EXPECT_EQ(again.cost_m, polished.cost_m) << what;
      EXPECT_EQ(again.waypoints, polished.waypoints) << what;
    }
  }
  EXPECT_GE(runs, 15);
  EXPECT_GT(improved, runs / 2);
}

TEST(Polish, StraightensADetourToWithinOnePercentOfTheDirectRsPath) {
  const core::Scenario s = open_field();
  planner::MotionChecker motion(s, 0.05);
  const planner::PiecewisePath wiggly = through(s, motion, {{4, -6, -0.8}, {9, 7, 1.2}, {15, -4, 0.0}});
  const double direct = motion.rs().distance(s.init, s.goal);
  const planner::PiecewisePath best = planner::polish(wiggly, motion, 500, {}, 1);
  EXPECT_GT(planner::cost(wiggly), 1.5 * direct);
  EXPECT_LE(planner::cost(best), 1.01 * direct);
  EXPECT_GE(planner::cost(best), direct - 1e-9);  // nothing beats the RS distance
  EXPECT_EQ(best.front().start, s.init);
  const core::Pose end = planner::end_pose(best, motion.rs());
  EXPECT_NEAR(end.x, s.goal.x, 1e-9);
  EXPECT_NEAR(end.y, s.goal.y, 1e-9);
  EXPECT_NEAR(core::heading_difference(end.heading, s.goal.heading), 0.0, 1e-9);
}

TEST(Polish, AHugeCuspPenaltyTakesOutACuspThatTheShortestWordHas) {
  core::Scenario s = open_field();
  s.goal = {-12, 2, -1.5};  // the shortest RS path (14.8 m) changes gear once; one 0.3 m longer does not
  planner::MotionChecker motion(s, 0.05);
  const planner::PiecewisePath shortest{{s.init, motion.solve(s.init, s.goal)}};
  ASSERT_GE(planner::cusps(shortest), 1);
  ASSERT_EQ(planner::cusps({{s.init, motion.solve_cheapest(s.init, s.goal, {1000.0})}}), 0);
  const planner::PiecewisePath best = planner::polish(shortest, motion, 2000, {1000.0}, 1);
  EXPECT_EQ(planner::cusps(best), 0);
  EXPECT_GT(planner::cost(best), planner::cost(shortest));  // it drives further to keep its gear
}

TEST(Polish, NoTriesOrNoPathIsTheIdentity) {
  const core::Scenario s = open_field();
  planner::MotionChecker motion(s, 0.05);
  const planner::PiecewisePath wiggly = through(s, motion, {{4, -6, -0.8}});
  const planner::PiecewisePath same = planner::polish(wiggly, motion, 0, {2.0}, 1);
  ASSERT_EQ(same.size(), wiggly.size());
  EXPECT_EQ(planner::cost(same), planner::cost(wiggly));
  EXPECT_TRUE(planner::polish({}, motion, 100, {2.0}, 1).empty());
}
