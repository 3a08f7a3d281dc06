#pragma once
// The quality mode's Hybrid A* stage (not in the paper; docs/planner.md, "Quality
// mode"): the Accelerated RRT* finds its path first, as fast as in the paper's mode;
// then two Hybrid A* searches of a bounded number of expansions on the manoeuvre
// cost (coarse cells, then the configured ones), whose lattice finds the short
// manoeuvres with few cusps that RRT* refinement converges to slowly. The
// cheapest manoeuvre of the three is the answer.
#include "parkstack/core/scenario.hpp"
#include "parkstack/planner/options.hpp"
#include "parkstack/planner/result.hpp"
#include "budget.hpp"

namespace parkstack::planner::detail {

PlanResult plan_arrt_then_hybrid(const core::Scenario& scenario, const PlannerOptions& options, const Budget& budget);

}  // namespace parkstack::planner::detail
