// Hybrid A* on every shipped scenario: a path from init to the goal that passes
// core's swept check at 0.01 m, within the car's curvature everywhere (checked
// from the sampled poses alone), and that neither heuristic overrates.
#include <gtest/gtest.h>

#include <cmath>

#include "parkstack/planner/obstacle_distance_grid.hpp"
#include "parkstack/planner/reeds_shepp.hpp"
#include "planner_test_util.hpp"
#include "test_support.hpp"

using namespace parkstack;

namespace {

// Checked from the sampled poses alone: the turn between two samples over the
// distance between them (a chord, a little shorter than its arc).
void expect_curvature_within_limit(const core::Scenario& s, const core::Path& path, const std::string& what) {
  const double limit = s.car.max_curvature() * (1.0 + 1e-3) + 1e-9;
  for (std::size_t i = 1; i < path.points.size(); ++i) {
    const double d = core::distance(path.points[i - 1].pose, path.points[i].pose);
    if (d < 1e-6) continue;  // a cusp: the same pose twice
    const double turn = core::heading_difference(path.points[i - 1].pose.heading, path.points[i].pose.heading);
    ASSERT_LE(turn / d, limit) << what << " sample " << i;
  }
}

}  // namespace

class HybridAstarEveryScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(HybridAstarEveryScenario, PathIsValidAndWithinTheCurvatureLimit) {
  const core::Scenario s = scenarios::load(GetParam());
  const auto r = planner::plan(s, hybrid_astar_options());
  ASSERT_EQ(r.status, planner::PlanStatus::found) << s.name << ": " << planner::failure_reason(r, hybrid_astar_options());
  expect_valid_path(s, r.path, s.name);
  expect_valid_path(s, r.path_before_opt, s.name + " before opt");
  expect_curvature_within_limit(s, r.path, s.name);
  expect_curvature_within_limit(s, r.path_before_opt, s.name + " before opt");
  EXPECT_GT(r.stats.iterations, 0);
  EXPECT_GT(r.stats.collision_checks, 0);

  // Neither heuristic overrates what is left of a path that exists (the grid's by
  // at most its 8-connected overestimate), from any pose on the path found. What
  // is left is summed over chords, 1e-5 shorter than the arcs at this spacing.
  const planner::ObstacleDistanceGrid grid(s, planner::HybridAstarOptions{}.heuristic_cell_m);
  const planner::ReedsShepp rs(s.car.min_turning_radius, planner::RsSolver::ompl);
  double left = r.path.length();
  for (std::size_t i = 0; i < r.path.points.size(); i += 10) {
    const core::Pose& p = r.path.points[i].pose;
    EXPECT_LE(rs.distance(p, s.goal), left * (1.0 + 1e-3) + 1e-6) << s.name << " sample " << i;
    EXPECT_LE(grid.distance_m(p.x, p.y), 1.09 * left + 1e-6) << s.name << " sample " << i;
    for (std::size_t k = i; k < std::min(i + 10, r.path.points.size() - 1); ++k)
      left -= core::distance(r.path.points[k].pose, r.path.points[k + 1].pose);
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, HybridAstarEveryScenario, ::testing::ValuesIn(test::shipped_scenarios()),
                         [](const auto& p) {
                           std::string name = std::filesystem::path(p.param).stem().string();
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

