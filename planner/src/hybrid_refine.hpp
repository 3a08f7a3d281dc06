#pragma once
// The quality mode's Hybrid A* stage (not in the paper; docs/planner.md, "Quality
// mode"): the Accelerated RRT* finds its path as fast as in the paper's mode, and
// two Hybrid A* searches of a bounded number of expansions on the manoeuvre cost
// (coarse cells, and the configured ones), whose lattice finds the short manoeuvres
// with few cusps that RRT* refinement converges to slowly; the three run on two
// threads. The cheapest manoeuvre of the three is the answer, chosen in that order.
#include "parkstack/core/scenario.hpp"
#include "parkstack/planner/options.hpp"
#include "parkstack/planner/result.hpp"
#include "budget.hpp"

namespace parkstack::planner::detail {

PlanResult plan_arrt_then_hybrid(const core::Scenario& scenario, const PlannerOptions& options, const Budget& budget);

}  // namespace parkstack::planner::detail
