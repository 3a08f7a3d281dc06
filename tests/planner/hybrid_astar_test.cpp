// Hybrid A*'s parts that run in a moment (so also under ASan/UBSan in CI): its
// 2D heuristic against closed-form grid distances, a whole Dijkstra written here
// and the exact collision checker; determinism, no path and budgets, and a
// search from either end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <queue>
#include <vector>

#include "parkstack/core/random.hpp"
#include "parkstack/planner/obstacle_distance_grid.hpp"
#include "parkstack/planner/reeds_shepp.hpp"
#include "planner_test_util.hpp"
#include "test_support.hpp"

using namespace parkstack;

namespace {

core::Scenario open_field() {
  core::Scenario s;
  s.car = test::mid_size_car();
  s.bounds = {-20.0, 20.0, -20.0, 20.0};
  s.init = {-10.0, 0.0, 0.0};
  s.goal = {0.0, 0.0, 0.0};
  return s;
}

}  // namespace

TEST(ObstacleDistanceGrid, EqualsTheOctileDistanceInOpenSpace) {
  const core::Scenario s = open_field();
  const planner::ObstacleDistanceGrid grid(s, 0.25);
  const int gc = static_cast<int>((s.goal.x - s.bounds.x_min) / 0.25), gr = static_cast<int>((s.goal.y - s.bounds.y_min) / 0.25);
  for (const auto& [dc, dr] : {std::pair{0, 0}, {10, 0}, {0, -7}, {5, 5}, {-12, 3}, {20, -30}}) {
    const double straight = std::abs(std::abs(dc) - std::abs(dr)), diagonal = std::min(std::abs(dc), std::abs(dr));
    EXPECT_NEAR(grid.cell_distance_m(gc + dc, gr + dr), 0.25 * (straight + std::sqrt(2.0) * diagonal), 1e-9)
        << dc << ", " << dr;
  }
}

TEST(ObstacleDistanceGrid, GoesRoundAWall) {
  // A wall from y = -10 to 10 at x = -5 between init and goal: the way round
  // its end is at least the two straight legs past it.
  core::Scenario s = open_field();
  s.obstacles.segments.push_back({{-5.0, -10.0}, {-5.0, 10.0}});
  const planner::ObstacleDistanceGrid grid(s, 0.25);
  const double legs = std::hypot(5.0, 10.0) + std::hypot(5.0, 10.0);
  EXPECT_GE(grid.distance_m(s.init.x, s.init.y), legs - 2.0 * 0.25);
  EXPECT_LE(grid.distance_m(s.init.x, s.init.y), 1.09 * (legs + 2.0 * planner::inscribed_axle_radius(s.car)));
  // Walled in on all sides: no way at all.
  s.obstacles.segments = {{{-2, -2}, {2, -2}}, {{2, -2}, {2, 2}}, {{2, 2}, {-2, 2}}, {{-2, 2}, {-2, -2}}};
  const planner::ObstacleDistanceGrid walled(s, 0.25);
  EXPECT_TRUE(std::isinf(walled.distance_m(s.init.x, s.init.y)));
}

TEST(ObstacleDistanceGrid, NeverBlocksTheCellOfAFreePose) {
  // The exact checker is the oracle: a pose it finds free has its axle in an unblocked cell.
  const core::Scenario s = scenarios::load(kScenarioDir / "tpcap/Case4.csv");
  const core::CollisionChecker checker(s.car, s.bounds, s.obstacles);
  for (const double cell : {0.1, 0.25, 0.5}) {
    const planner::ObstacleDistanceGrid grid(s, cell);
    core::Rng rng(7);
    int free = 0, blocked_cells = 0;
    for (int c = 0; c < grid.columns(); ++c)
      for (int r = 0; r < grid.rows(); ++r) blocked_cells += grid.blocked(c, r);
    for (int i = 0; i < 20000; ++i) {
      const core::Pose p{rng.uniform(s.bounds.x_min, s.bounds.x_max), rng.uniform(s.bounds.y_min, s.bounds.y_max),
                         rng.uniform(-M_PI, M_PI)};
      if (checker.collides(p)) continue;
      ++free;
      const int c = static_cast<int>((p.x - s.bounds.x_min) / grid.cell_m()), r = static_cast<int>((p.y - s.bounds.y_min) / grid.cell_m());
      ASSERT_FALSE(grid.blocked(c, r)) << "cell " << cell << " pose " << p.x << ", " << p.y;
      ASSERT_TRUE(std::isfinite(grid.distance_m(p.x, p.y)));
    }
    EXPECT_GT(free, 1000);
    EXPECT_GT(blocked_cells, 0) << cell;  // the obstacles are there
  }
}

// The grid works its Dijkstra out only as far as the queries need, with a bucket
// queue. Oracle: a whole 8-connected Dijkstra with a binary heap over the grid's
// own blocked cells, written here, whose distances the grid's are to the bit; and
// two grids asked in opposite orders give the same distances.
TEST(ObstacleDistanceGrid, AsksInAnyOrderGiveTheWholeDijkstrasDistances) {
  const core::Scenario s = scenarios::load(kScenarioDir / "tpcap/Case4.csv");
  const planner::ObstacleDistanceGrid near_first(s, 0.25), far_first(s, 0.25);
  const int columns = near_first.columns(), rows = near_first.rows();
  const auto cell_of = [&](int c, int r) { return static_cast<std::size_t>(r) * columns + c; };
  std::vector<double> oracle(static_cast<std::size_t>(columns) * rows, std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const std::size_t goal = cell_of(static_cast<int>((s.goal.x - s.bounds.x_min) / 0.25),
                                   static_cast<int>((s.goal.y - s.bounds.y_min) / 0.25));
  oracle[goal] = 0.0;
  open.push({0.0, goal});
  while (!open.empty()) {
    const auto [d, k] = open.top();
    open.pop();
    if (d > oracle[k]) continue;
    const int c = static_cast<int>(k % columns), r = static_cast<int>(k / columns);
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const int nc = c + dc, nr = r + dr;
        if ((dc == 0 && dr == 0) || nc < 0 || nr < 0 || nc >= columns || nr >= rows || near_first.blocked(nc, nr)) continue;
        const double next = d + 0.25 * (dc != 0 && dr != 0 ? std::sqrt(2.0) : 1.0);
        if (next < oracle[cell_of(nc, nr)]) open.push({oracle[cell_of(nc, nr)] = next, cell_of(nc, nr)});
      }
  }
  std::vector<std::pair<int, int>> cells;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) cells.push_back({c, r});
  std::sort(cells.begin(), cells.end(), [&](const auto& a, const auto& b) {
    return oracle[cell_of(a.first, a.second)] < oracle[cell_of(b.first, b.second)];
  });
  std::vector<double> asked_near(cells.size()), asked_far(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) asked_near[i] = near_first.cell_distance_m(cells[i].first, cells[i].second);
  for (std::size_t i = cells.size(); i-- > 0;) asked_far[i] = far_first.cell_distance_m(cells[i].first, cells[i].second);
  int unreachable = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    ASSERT_EQ(asked_near[i], asked_far[i]) << cells[i].first << ", " << cells[i].second;
    const double want = oracle[cell_of(cells[i].first, cells[i].second)];
    if (std::isinf(want)) {
      ASSERT_TRUE(std::isinf(asked_near[i]));
      ++unreachable;
    } else {
      ASSERT_EQ(asked_near[i], want) << cells[i].first << ", " << cells[i].second;  // to the bit
    }
  }
  EXPECT_GT(unreachable, 0);  // the obstacles' blocked cells are there
}

TEST(ObstacleDistanceGrid, CoarsensRatherThanExhaustMemory) {
  core::Scenario s = open_field();
  s.bounds = {-1e5, 1e5, -1e5, 1e5};
  const planner::ObstacleDistanceGrid grid(s, 0.25);
  EXPECT_LE(static_cast<long>(grid.columns()) * grid.rows(), planner::ObstacleDistanceGrid::kMaxCells + 2 * 4000);
}

TEST(HybridAstar, IsDeterministic) {
  for (const char* file : {"examples/parallel_short_slot.json", "tpcap/Case4.csv"}) {
    const core::Scenario s = scenarios::load(kScenarioDir / file);
    const auto a = planner::plan(s, hybrid_astar_options()), b = planner::plan(s, hybrid_astar_options());
    ASSERT_EQ(a.status, planner::PlanStatus::found) << file;
    EXPECT_EQ(a.stats.iterations, b.stats.iterations) << file;
    ASSERT_EQ(a.path.points.size(), b.path.points.size()) << file;
    for (std::size_t i = 0; i < a.path.points.size(); ++i) ASSERT_EQ(a.path.points[i].pose, b.path.points[i].pose) << file;
  }
}

TEST(HybridAstar, AWalledInGoalHasNoPathAndAnIterationBudgetIsKept) {
  core::Scenario s = open_field();
  s.obstacles.segments = {{{-3, -3}, {5, -3}}, {{5, -3}, {5, 3}}, {{5, 3}, {-3, 3}}, {{-3, 3}, {-3, -3}}};
  const auto r = planner::plan(s, hybrid_astar_options());
  EXPECT_EQ(r.status, planner::PlanStatus::no_path);
  EXPECT_EQ(planner::failure_reason(r, hybrid_astar_options()).rfind("the search ran out of states after ", 0), 0u);
  // A far goal behind a wall with a gap: the search stops at its budget.
  s = open_field();
  s.obstacles.segments = {{{-5, -19}, {-5, 14}}};
  const auto budgeted = planner::plan(s, hybrid_astar_options(500));
  EXPECT_EQ(budgeted.status, planner::PlanStatus::timeout);
  EXPECT_EQ(budgeted.stats.iterations, 500);
}

TEST(HybridAstar, SearchingFromEitherEndGivesAValidPath) {
  const core::Scenario s = scenarios::load(kScenarioDir / "examples/parallel_tight.json");
  for (const bool tighter : {true, false}) {
    planner::PlannerOptions o = hybrid_astar_options();
    o.hybrid.from_tighter_end = tighter;
    const auto r = planner::plan(s, o);
    ASSERT_EQ(r.status, planner::PlanStatus::found) << tighter;
    expect_valid_path(s, r.path, tighter ? "from the tighter end" : "from init");
  }
}

// Forward only (issue 30's check that a long reverse was needed): a goal behind
// the car in the open is reached by turning round forwards; in a corridor
// narrower than a U-turn it is not reached at all, where reversing does it.
TEST(HybridAstar, ForwardOnlyTurnsRoundInTheOpenAndNotInACorridor) {
  core::Scenario s = open_field();
  s.init = {0.0, 0.0, 0.0};
  s.goal = {-6.0, 0.0, 0.0};  // 6 m straight behind, facing the same way
  planner::PlannerOptions o = hybrid_astar_options(200000);
  o.hybrid.forward_only = true;
  const auto open = planner::plan(s, o);
  ASSERT_EQ(open.status, planner::PlanStatus::found);
  expect_valid_path(s, open.path, "forward only, in the open");
  for (const auto& p : open.path.points) ASSERT_EQ(p.direction, core::Direction::forward);
  EXPECT_GT(open.path.length(), 6.0 + 2.0 * std::numbers::pi * s.car.min_turning_radius * 0.5);  // at least a turn
  // Walls 3 m either side of the axle's line: no U-turn fits (a 5 m radius).
  s.obstacles.segments = {{{-19.0, -3.0}, {19.0, -3.0}}, {{-19.0, 3.0}, {19.0, 3.0}}};
  const auto corridor = planner::plan(s, o);
  EXPECT_NE(corridor.status, planner::PlanStatus::found);
  o.hybrid.forward_only = false;
  const auto reversing = planner::plan(s, o);
  ASSERT_EQ(reversing.status, planner::PlanStatus::found);
  expect_valid_path(s, reversing.path, "reversing, in the corridor");
}
