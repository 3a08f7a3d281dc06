#pragma once
// OMPL's planners as baselines, behind the same interface and the same checks.
#include "parkstack/planner/plan.hpp"

namespace parkstack::planner::detail {

PlanResult plan_ompl(const core::Scenario& scenario, const PlannerOptions& options);

}  // namespace parkstack::planner::detail
