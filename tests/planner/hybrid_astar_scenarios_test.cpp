// Hybrid A* on every shipped scenario: a path from init to the goal that passes
// core's swept check at 0.01 m, within the car's curvature everywhere (checked
// from the sampled poses alone), and that neither heuristic overrates; and the
// weighted search against plain A* on a car park.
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

// Weighted A* (heuristic_weight, issue 32): on a car park, where plain A* floods
// the aisles its heuristic underrates, the default weight expands far fewer nodes
// for a valid path within the weight's bound of plain A*'s (at commit a659060:
// 47,770 expansions at weight 1, 4,205 at 1.2, 70.56 m against 72.21 m). The
// search is deterministic, so these are the same on every run.
TEST(HybridAstarWeighted, ExpandsFarLessOnACarParkForAPathWithinTheWeight) {
  const core::Scenario s = scenarios::load(kScenarioDir / "lots/lot_two_aisles_far.json");
  planner::PlannerOptions plain = hybrid_astar_options();
  plain.hybrid.heuristic_weight = 1.0;
  const planner::PlannerOptions weighted = hybrid_astar_options();
  ASSERT_GT(weighted.hybrid.heuristic_weight, 1.0);
  const auto a = planner::plan(s, plain), w = planner::plan(s, weighted);
  ASSERT_EQ(a.status, planner::PlanStatus::found);
  ASSERT_EQ(w.status, planner::PlanStatus::found);
  expect_valid_path(s, w.path, "weighted");
  EXPECT_LT(w.stats.iterations * 4, a.stats.iterations);
  EXPECT_LE(*w.cost_m, weighted.hybrid.heuristic_weight * *a.cost_m);
}
