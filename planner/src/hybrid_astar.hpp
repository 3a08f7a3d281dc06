#pragma once
// Hybrid A* (Dolgov, Thrun, Montemerlo & Diebel 2008, "Practical Search
// Techniques in Path Planning for Autonomous Driving"): the industry's parking
// planner, as a baseline and an option beside the paper's Accelerated RRT*.
#include "parkstack/core/scenario.hpp"
#include "parkstack/planner/options.hpp"
#include "parkstack/planner/result.hpp"
#include "budget.hpp"

namespace parkstack::planner::detail {

PlanResult plan_hybrid_astar(const core::Scenario& scenario, const PlannerOptions& options, const Budget& budget);

}  // namespace parkstack::planner::detail
