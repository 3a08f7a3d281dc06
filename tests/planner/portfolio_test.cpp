// The portfolio against its stages run alone: where Hybrid A* finds a path the
// answer is Hybrid A*'s, on a finer contact lattice when the default one runs
// out of states, and where it does not the answer is the Accelerated RRT*'s,
// with the work of both counted.
#include <gtest/gtest.h>

#include "planner_test_util.hpp"

using namespace parkstack;

namespace {

planner::PlannerOptions portfolio_options(std::int64_t iterations) {
  planner::PlannerOptions o = hybrid_astar_options(iterations);
  o.planner = planner::PlannerKind::portfolio;
  return o;
}

void expect_same_path(const core::Path& a, const core::Path& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) ASSERT_EQ(a.points[i].pose, b.points[i].pose) << "sample " << i;
}

}  // namespace

TEST(Portfolio, WhereHybridAstarFindsAPathItIsTheAnswer) {
  const core::Scenario s = scenarios::load((kScenarioDir / "examples/garage.json").string());
  const auto hybrid = planner::plan(s, hybrid_astar_options());
  const auto portfolio = planner::plan(s, portfolio_options(2'000'000));
  ASSERT_EQ(hybrid.status, planner::PlanStatus::found);
  ASSERT_EQ(portfolio.status, planner::PlanStatus::found);
  expect_same_path(portfolio.path, hybrid.path);
  EXPECT_EQ(portfolio.stats.iterations, hybrid.stats.iterations);
  expect_valid_path(s, portfolio.path, "garage");
}

TEST(Portfolio, ALatticeThatRunsOutOfStatesIsRefined) {
  // TPCAP Case7 as a closed-loop run plans it (turning radius x1.1, 5 cm more
  // margin): the default contact lattice (5) runs out of states, 10 finds it.
  core::Scenario s = scenarios::load((kScenarioDir / "tpcap_benchmark/Case7.csv").string());
  s.car.min_turning_radius *= 1.1;
  s.car.safety_margin += 0.05;
  const auto coarse = planner::plan(s, hybrid_astar_options());
  ASSERT_EQ(coarse.status, planner::PlanStatus::no_path);
  planner::PlannerOptions fine = hybrid_astar_options();
  fine.hybrid.contact_refinement = 10;
  const auto refined = planner::plan(s, fine);
  ASSERT_EQ(refined.status, planner::PlanStatus::found);

  const auto portfolio = planner::plan(s, portfolio_options(2'000'000));
  ASSERT_EQ(portfolio.status, planner::PlanStatus::found);
  expect_same_path(portfolio.path, refined.path);
  EXPECT_EQ(portfolio.stats.iterations, coarse.stats.iterations + refined.stats.iterations);
  expect_valid_path(s, portfolio.path, "Case7");
}

TEST(Portfolio, WhereHybridAstarDoesNotTheAcceleratedRrtStarAnswersWithWhatIsLeft) {
  // 100 expansions are not enough for Hybrid A* across the obstacle field; the
  // sampling planner finds a path within the same count.
  const core::Scenario s = scenarios::load((kScenarioDir / "examples/obstacle_field.json").string());
  const auto hybrid = planner::plan(s, hybrid_astar_options(100));
  ASSERT_EQ(hybrid.status, planner::PlanStatus::timeout);
  planner::PlannerOptions arrt = hybrid_astar_options(100);
  arrt.planner = planner::PlannerKind::arrt;
  const auto sampled = planner::plan(s, arrt);
  ASSERT_EQ(sampled.status, planner::PlanStatus::found);

  const auto portfolio = planner::plan(s, portfolio_options(100));
  ASSERT_EQ(portfolio.status, planner::PlanStatus::found);
  expect_same_path(portfolio.path, sampled.path);
  EXPECT_EQ(portfolio.stats.iterations, hybrid.stats.iterations + sampled.stats.iterations);
  ASSERT_TRUE(portfolio.stats.time_to_first_path_s);
  EXPECT_LE(*portfolio.stats.time_to_first_path_s, portfolio.stats.elapsed_s);  // counted from the portfolio's start
  EXPECT_GT(portfolio.stats.collision_checks, sampled.stats.collision_checks);
  expect_valid_path(s, portfolio.path, "obstacle_field");
}
