#include "hybrid_refine.hpp"

#include <algorithm>

#include "arrt.hpp"
#include "hybrid_stage.hpp"
#include "stages.hpp"

namespace parkstack::planner::detail {

namespace {
// The Accelerated RRT* gets at most this share of the time budget: where it finds
// no path (a slot that its RS steps do not enter), Hybrid A* still gets the rest.
constexpr double kSampledShare = 0.7;
}  // namespace

PlanResult plan_arrt_then_hybrid(const core::Scenario& scenario, const PlannerOptions& options) {
  const auto start = StageClock::now();
  PlannerOptions sampled = options;
  sampled.time_budget_s = kSampledShare * options.time_budget_s;
  PlanResult total = plan_arrt(scenario, sampled);
  PlannerOptions hybrid = options;
  // An expansion count, not a time, so that a seed gives the same answer; the
  // time budget left still bounds it.
  hybrid.max_iterations = options.hybrid_refine_expansions;
  const double offset_s = seconds_since(start);
  hybrid.time_budget_s = std::max(0.0, options.time_budget_s - offset_s);
  PlanResult lattice = plan_hybrid_stage(scenario, hybrid);
  const auto sampled_cost = manoeuvre_cost_m(total, options.cusp_penalty_m);
  const auto lattice_cost = manoeuvre_cost_m(lattice, options.cusp_penalty_m);
  if (lattice_cost && (!sampled_cost || *lattice_cost < *sampled_cost)) {
    take_stage(total, std::move(lattice), offset_s);
  } else {
    add_stage_work(total.stats, lattice.stats, offset_s);
  }
  total.stats.elapsed_s = seconds_since(start);
  return total;
}

}  // namespace parkstack::planner::detail
