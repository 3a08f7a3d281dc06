#pragma once
// Hybrid A* (Dolgov, Thrun, Montemerlo & Diebel 2008, "Practical Search
// Techniques in Path Planning for Autonomous Driving"): the industry's parking
// planner, as a baseline and an option beside the paper's Accelerated RRT*.
#include <limits>

#include "parkstack/core/scenario.hpp"
#include "parkstack/planner/options.hpp"
#include "parkstack/planner/result.hpp"
#include "budget.hpp"

namespace parkstack::planner::detail {

/// A path no dearer (by the search's own cost) than cost_bound_m is searched for: the
/// search ends, with no_path, once the cheapest open node's f (a lower bound on any
/// path through it) is above the bound. Infinite: no bound (every planner's use).
PlanResult plan_hybrid_astar(const core::Scenario& scenario, const PlannerOptions& options, const Budget& budget,
                             double cost_bound_m = std::numeric_limits<double>::infinity());

}  // namespace parkstack::planner::detail
