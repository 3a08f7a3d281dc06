#pragma once
// The paper's Accelerated RRT* (Algorithm 1).
#include "parkstack/core/scenario.hpp"
#include "parkstack/planner/options.hpp"
#include "parkstack/planner/result.hpp"
#include "budget.hpp"

namespace parkstack::planner::detail {

PlanResult plan_arrt(const core::Scenario& scenario, const PlannerOptions& options, const Budget& budget);

}  // namespace parkstack::planner::detail
