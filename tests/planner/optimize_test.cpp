// Property: path optimisation never increases the cost and never returns a
// colliding path, on many first paths of several scenarios.
#include <gtest/gtest.h>

#include "parkstack/planner/optimize.hpp"
#include "planner_test_util.hpp"

using namespace parkstack;

TEST(Optimize, DijkstraAndSmartNeverWorseNeverColliding) {
  int improved = 0, runs = 0;
  for (const char* name : {"paper/parallel_no_obstacle.json", "paper/parallel_circle_2.json", "examples/alley_turnaround.json",
                           "tpcap/Case1.csv", "tpcap/Case9.csv"}) {
    const core::Scenario s = scenarios::load(kScenarioDir / name);
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
      for (auto opt : {planner::Optimization::dijkstra, planner::Optimization::smart}) {
        planner::PlannerOptions o;
        o.seed = seed;
        o.opt = opt;
        o.max_iterations = 20000;
        o.time_budget_s = 300.0;  // the iteration budget decides, not the load
        const auto r = planner::plan(s, o);
        if (r.status != planner::PlanStatus::found) continue;
        ++runs;
        EXPECT_LE(*r.cost_m, *r.cost_before_opt_m + 1e-9) << name << " seed " << seed;
        improved += *r.cost_m < *r.cost_before_opt_m - 1e-6;
        expect_valid_path(s, r.path, std::string(name) + " " + planner::to_string(opt));
        EXPECT_NEAR(r.path.length(), *r.cost_m, 0.02 * *r.cost_m + 0.05);  // the samples follow the pieces
      }
    }
  }
  EXPECT_GE(runs, 100);
  EXPECT_GT(improved, runs / 4);  // it does something
}

TEST(Optimize, DijkstraShortcutsAWastefulDetour) {
  // init -> far away -> back to the goal: the optimiser must find the direct RS path.
  core::Scenario s;
  s.car.min_turning_radius = 5.0;
  s.bounds = {-50, 50, -50, 50};
  s.init = {0, 0, 0};
  s.goal = {10, 0, 0};
  planner::MotionChecker motion(s, 0.05);
  const core::Pose detour{5, 20, 1.0};
  const planner::PiecewisePath path{{s.init, motion.solve(s.init, detour)}, {detour, motion.solve(detour, s.goal)}};
  const auto best = planner::optimize_dijkstra(path, motion);
  EXPECT_NEAR(planner::cost(best), 10.0, 1e-6);
  EXPECT_LT(planner::cost(best), planner::cost(path));
}
