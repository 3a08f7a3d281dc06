#pragma once
// Hybrid A* (Dolgov, Thrun, Montemerlo & Diebel 2008, "Practical Search
// Techniques in Path Planning for Autonomous Driving"): the industry's parking
// planner, as a baseline and an option beside the paper's Accelerated RRT*.
#include "parkstack/planner/plan.hpp"

namespace parkstack::planner::detail {

PlanResult plan_hybrid_astar(const core::Scenario& scenario, const PlannerOptions& options);

}  // namespace parkstack::planner::detail
