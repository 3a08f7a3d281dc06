#pragma once
// OMPL's planners as baselines, behind the same interface and the same checks.
#include "parkstack/core/scenario.hpp"
#include "parkstack/planner/options.hpp"
#include "parkstack/planner/result.hpp"
#include "budget.hpp"

namespace parkstack::planner::detail {

PlanResult plan_ompl(const core::Scenario& scenario, const PlannerOptions& options, const Budget& budget);

}  // namespace parkstack::planner::detail
