#pragma once
// The paper's Accelerated RRT* (Algorithm 1).
#include "parkstack/planner/plan.hpp"

namespace parkstack::planner::detail {

PlanResult plan_arrt(const core::Scenario& scenario, const PlannerOptions& options);

}  // namespace parkstack::planner::detail
