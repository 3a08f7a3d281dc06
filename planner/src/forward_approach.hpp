#pragma once
// The forward approach (issue 30; not in the paper): where a plan reverses
// further than long_reverse_m in one stretch, a driver would drive forward to
// near where the stretch ends and reverse only its last long_reverse_m. For each
// such stretch A -> B, a forward-only Hybrid A* (HybridAstarOptions::forward_only)
// searches from A to P, the pose long_reverse_m before B along the stretch, and
// the waypoint polish (polish_tries, joins that stay forward) smooths its lattice
// path; the path with that forward way in place of A -> P is kept where it is cheaper by
// the manoeuvre cost with the long reverse charged
// (PlannerOptions::manoeuvre_cost_with_long_reverse). Where no forward way is
// found the stretch stays: on that lattice, within that count, it was needed.
// Before the stretches, the whole route in one gear: a forward-only search from
// init to goal (a bay entered nose first) and one from the goal to init driven
// backwards (a single reverse into a slot), each bounded by the length at which it
// would cost what the plan does (plan_hybrid_astar_within), kept where cheaper.
#include "parkstack/core/scenario.hpp"
#include "parkstack/planner/options.hpp"
#include "parkstack/planner/result.hpp"
#include "budget.hpp"

namespace parkstack::planner::detail {

/// Replaces the result's long reverse stretches by forward approaches where that is
/// cheaper (nothing when options.long_reverse_penalty is 0 or the result has no path).
/// Each search counts its expansions as the quality mode's Hybrid A* stage does
/// (hybrid_refine_expansions, or max_iterations where that is 0), within the budget's clock.
void take_forward_approaches(const core::Scenario& scenario, const PlannerOptions& options, const Budget& budget,
                             PlanResult& result);

}  // namespace parkstack::planner::detail
