#pragma once
// Independent checks of a returned path: starts at init, ends within the
// goal tolerance, and passes core's swept check at a finer step.
#include <gtest/gtest.h>

#include <filesystem>

#include "parkstack/core/collision.hpp"
#include "parkstack/planner/plan.hpp"
#include "parkstack/scenarios/load.hpp"

inline const std::filesystem::path kScenarioDir = std::filesystem::path(PARKSTACK_SOURCE_DIR) / "scenarios";

inline void expect_valid_path(const parkstack::core::Scenario& s, const parkstack::core::Path& path,
                              const std::string& what) {
  using namespace parkstack;
  ASSERT_FALSE(path.empty()) << what;
  EXPECT_EQ(path.points.front().pose, s.init) << what;
  EXPECT_TRUE(core::within_goal(s, path.points.back().pose)) << what << ": ends at " << path.points.back().pose.x
                                                             << ", " << path.points.back().pose.y;
  const core::CollisionChecker checker(s.car, s.bounds, s.obstacles);
  const auto poses = path.poses();
  EXPECT_FALSE(checker.path_collides(poses, 0.01)) << what << ": collides";
  for (std::size_t i = 1; i < path.points.size(); ++i)
    ASSERT_LE(core::distance(path.points[i - 1].pose, path.points[i].pose), 0.1 + 1e-9) << what << " sample " << i;
}

/// Hybrid A* with an iteration budget, so the outcome does not depend on the
/// machine's load; the time budget only guards against a hang.
inline parkstack::planner::PlannerOptions hybrid_astar_options(std::int64_t iterations = 2'000'000) {
  parkstack::planner::PlannerOptions o;
  o.planner = parkstack::planner::PlannerKind::hybrid_astar;
  o.max_iterations = iterations;
  o.time_budget_s = 300.0;
  return o;
}
