#pragma once
// Hybrid A* as a stage of a planner made of stages (the portfolio, the quality
// mode's Hybrid A* stage): a complete search that ran out of states on one
// lattice says nothing of a finer one, so it searches again on a contact lattice
// twice as fine (5, 10, 20), within the stage's time budget.
#include "parkstack/core/scenario.hpp"
#include "parkstack/planner/options.hpp"
#include "parkstack/planner/result.hpp"
#include "budget.hpp"

namespace parkstack::planner::detail {

/// Hybrid A* with `hybrid`'s settings within `budget`, refined as above; the
/// attempts' work adds up, times counted from the stage's start. The budget's
/// count applies to each attempt, so that a seed still gives one path.
PlanResult plan_hybrid_stage(const core::Scenario& scenario, PlannerOptions hybrid, const Budget& budget);

}  // namespace parkstack::planner::detail
