#pragma once
// A portfolio of the two planners that complement each other on parking
// (measured: docs/planner.md, "Portfolio"): Hybrid A* first, for its short
// manoeuvres, on finer contact lattices while it runs out of states; then the
// Accelerated RRT* with the budget that is left, where the search crawls.
#include "parkstack/core/scenario.hpp"
#include "parkstack/planner/options.hpp"
#include "parkstack/planner/result.hpp"
#include "budget.hpp"

namespace parkstack::planner::detail {

PlanResult plan_portfolio(const core::Scenario& scenario, const PlannerOptions& options, const Budget& budget);

}  // namespace parkstack::planner::detail
