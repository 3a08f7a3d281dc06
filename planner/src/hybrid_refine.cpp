#include "hybrid_refine.hpp"

#include <array>
#include <cstdint>
#include <future>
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
  // The searches do not depend on the sampling's path, so they run on a thread of
  // their own beside it (on a car park each took about half of the plan). Each
  // stage is what it would be alone and the answer is chosen below in the same
  // order, so the plan is the one the stages give one after the other.
  struct Search {
    PlanResult result;
    double offset_s = 0.0;  // when it started, after the start of the whole plan
  };
  std::future<std::array<Search, 2>> lattices = std::async(std::launch::async, [&] {
    std::array<Search, 2> done;
    done[0].offset_s = seconds_since(start);
    done[0].result = plan_hybrid_astar(scenario, coarse, searches);
    done[1].offset_s = seconds_since(start);
    done[1].result = plan_hybrid_stage(scenario, fine, searches);
    return done;
  });
  PlanResult total = plan_arrt(scenario, options, budget.share(kSampledShare));
  // Each search's path replaces the answer where its manoeuvre is cheaper.
  std::optional<double> best_cost = manoeuvre_cost_m(total, options.manoeuvre_cost());
  for (Search& search : lattices.get()) {
    const auto cost = manoeuvre_cost_m(search.result, options.manoeuvre_cost());
    if (cost && (!best_cost || *cost < *best_cost)) {
      best_cost = cost;
      take_stage(total, std::move(search.result), search.offset_s);
    } else {
      add_stage_work(total.stats, search.result.stats, search.offset_s);
    }
  }
  total.stats.elapsed_s = seconds_since(start);
  return total;
}

}  // namespace parkstack::planner::detail
