#pragma once
// The budget of every plan a closed-loop run makes (`run`, `bench --mode run`,
// Python's run() and execute(), and their replans): counts, not seconds, so that
// a scenario and seed give the same plan, trace and verdict on any machine and
// under any load. The wall clock stays as a cap, set far above the time the
// counts take here, so that a busy machine reaches the counts first; where it is
// reached all the same, failure_reason says "timeout (wall clock)".
//
// The counts are per stage: max_iterations bounds the planner's own search (the
// Accelerated RRT*'s iterations, Hybrid A*'s expansions, the OMPL planners'
// termination checks; the portfolio's Hybrid A* stage and then its Accelerated
// RRT* each get as many), and the quality mode's Hybrid A* searches have their
// own, hybrid_refine_expansions each. Chosen (docs/closed_loop.md, "Deterministic
// budgets") so that each planner solves at least what the former 10 s wall-clock
// budget solved on this project's 2-core machine, in about that time.
#include <cstdint>

#include "parkstack/planner/options.hpp"

namespace parkstack::planner {

struct ClosedLoopBudget {
  PlannerKind planner;
  std::int64_t iterations;  // max_iterations: see above for what one counts per planner
};

inline constexpr ClosedLoopBudget kClosedLoopBudgets[] = {
    {PlannerKind::arrt, 25'000},
    {PlannerKind::hybrid_astar, 650'000},
    {PlannerKind::portfolio, 100'000},
    // An OMPL iteration costs a hundred times more on alley_turnaround than on the
    // paper's slot (bench/iteration_rates.sh): these are 10 s on the paper's slot, and
    // where they take longer than the cap the clock ends the plan, reported so.
    {PlannerKind::ompl_rrtconnect, 160'000},
    {PlannerKind::ompl_rrtstar, 60'000},
    {PlannerKind::ompl_informed_rrtstar, 60'000},
    {PlannerKind::ompl_bitstar, 45'000},
};

/// The wall-clock cap of a closed-loop plan (s), unless one is given.
inline constexpr double kClosedLoopWallClockCapS = 60.0;

inline std::int64_t closed_loop_iterations(PlannerKind k) {
  for (const auto& b : kClosedLoopBudgets)
    if (b.planner == k) return b.iterations;
  return kClosedLoopBudgets[0].iterations;
}

/// The closed loop's budget for o.planner: max_iterations unless `iterations_given`,
/// the wall-clock cap unless `time_given` (the values given then stay).
inline void apply_closed_loop_budget(PlannerOptions& o, bool iterations_given, bool time_given) {
  if (!iterations_given) o.max_iterations = closed_loop_iterations(o.planner);
  if (!time_given) o.time_budget_s = kClosedLoopWallClockCapS;
}

}  // namespace parkstack::planner
