#pragma once
// The planner's one entry point: plan() serves the paper's Accelerated RRT*,
// Hybrid A*, the portfolio and the OMPL baselines alike. Its request and result
// types are options.hpp's and result.hpp's.
#include "parkstack/core/scenario.hpp"
#include "parkstack/planner/options.hpp"
#include "parkstack/planner/result.hpp"

namespace parkstack::planner {

/// Plans from scenario.init to scenario.goal. Same scenario, options and seed
/// with an iteration budget give the bit-identical path. The OMPL planners
/// draw from OMPL's process-global RNG: plan() reseeds it before each of their
/// runs and runs them one at a time in a process (a lock), so that a seed gives
/// the same OMPL run alone or among others.
PlanResult plan(const core::Scenario& scenario, const PlannerOptions& options);

}  // namespace parkstack::planner
