#pragma once
// The quality mode's Hybrid A* stage (not in the paper; docs/planner.md, "Quality
// mode"): the Accelerated RRT* finds its path first, as fast as in the paper's mode;
// then a Hybrid A* search of a bounded number of expansions, whose lattice search
// with costs on reversing and cusps finds the short manoeuvres that RRT*
// refinement converges to slowly. The cheaper manoeuvre of the two is the answer.
#include "parkstack/planner/plan.hpp"

namespace parkstack::planner::detail {

PlanResult plan_arrt_then_hybrid(const core::Scenario& scenario, const PlannerOptions& options);

}  // namespace parkstack::planner::detail
