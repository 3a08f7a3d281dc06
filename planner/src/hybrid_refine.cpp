#include "hybrid_refine.hpp"

#include <cstdint>
#include <functional>
#include <optional>

#include "arrt.hpp"
#include "hybrid_astar.hpp"
#include "hybrid_stage.hpp"
#include "stages.hpp"

namespace parkstack::planner::detail {

namespace {
// The Accelerated RRT* gets at most this share of the time budget: where it finds
// no path (a slot that its RS steps do not enter), Hybrid A* still gets the rest.
constexpr double kSampledShare = 0.7;
// The first Hybrid A* search runs on cells this many times the configured size:
// about four times fewer states, so that a way tens of metres long (TPCAP Case19)
// or a turn of many cusps (alley_turnaround) is found within the expansions; the
// second, on the configured cells, finds the manoeuvres of the tight slots.
constexpr double kCoarseCellFactor = 2.0;

// The stage is judged by the manoeuvre cost (manoeuvre_cost.hpp), so it searches on
// that cost: reversing at the reverse factor, no multiplier on arcs, the cusp
// penalty at each gear change. Hybrid A*'s own defaults (Nav2's) are for
// `--planner hybrid-astar`, whose flags do not apply to this stage.
PlannerOptions searching_on_the_manoeuvre_cost(const PlannerOptions& options) {
  PlannerOptions hybrid = options;
  hybrid.hybrid.reverse_penalty = options.reverse_factor;
  hybrid.hybrid.turn_penalty = 1.0;
  hybrid.hybrid.steer_change_penalty_m = 0.0;
  hybrid.hybrid.gear_change_penalty_m = options.cusp_penalty_m;
  hybrid.hybrid.heuristic_weight = kQualitySearchWeight;
  return hybrid;
}
}  // namespace

PlanResult plan_arrt_then_hybrid(const core::Scenario& scenario, const PlannerOptions& options, const Budget& budget) {
  const auto start = StageClock::now();
  // Each stage has its own count (max_iterations the sampling's, hybrid_refine_expansions
  // each search's: an expansion count, not a time, so that a seed gives the same
  // answer), so that where the sampling uses all of its budget the searches still
  // run; the wall clock is a cap over all of them.
  const Budget searches = budget.rest().counting(options.hybrid_refine_expansions);
  PlannerOptions fine = searching_on_the_manoeuvre_cost(options);
  PlannerOptions coarse = fine;
  coarse.planner = PlannerKind::hybrid_astar;
  coarse.hybrid.cell_size_m *= kCoarseCellFactor;
  // The stages do not depend on each other's paths, so they run on two threads,
  // the sampling and the fine search first (on a car park the two searches took
  // more than half of the plan). Each is what it would be alone, and the answer is
  // chosen below in the order of one after the other, so the plan is the same.
  struct Stage {
    PlanResult result;
    double offset_s = 0.0;  // when it started, after the start of the whole plan
  };
  Stage sampled, coarse_search, fine_search;
  const auto timed = [&start](Stage& stage, auto plan) {
    return [&stage, &start, plan] {
      stage.offset_s = seconds_since(start);
      stage.result = plan();
    };
  };
  const std::function<void()> stages[] = {
      timed(sampled, [&] { return plan_arrt(scenario, options, budget.share(kSampledShare)); }),
      timed(fine_search, [&] { return plan_hybrid_stage(scenario, fine, searches); }),
      timed(coarse_search, [&] { return plan_hybrid_astar(scenario, coarse, searches); })};
  run_on_two_threads(stages);
  PlanResult total = std::move(sampled.result);
  // Each search's path replaces the answer where its manoeuvre is cheaper.
  std::optional<double> best_cost = manoeuvre_cost_m(total, options.manoeuvre_cost());
  for (Stage* search : {&coarse_search, &fine_search}) {
    const auto cost = manoeuvre_cost_m(search->result, options.manoeuvre_cost());
    if (cost && (!best_cost || *cost < *best_cost)) {
      best_cost = cost;
      take_stage(total, std::move(search->result), search->offset_s);
    } else {
      add_stage_work(total.stats, search->result.stats, search->offset_s);
    }
  }
  total.stats.elapsed_s = seconds_since(start);
  return total;
}

}  // namespace parkstack::planner::detail
