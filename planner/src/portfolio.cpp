#include "portfolio.hpp"

#include <algorithm>

#include "arrt.hpp"
#include "hybrid_astar.hpp"
#include "stages.hpp"

namespace parkstack::planner::detail {

namespace {
// Hybrid A* gets this share of the time budget: where it finds a path at all it
// mostly does so in well under it, and where it crawls (a long corridor) the
// sampling planner needs the rest.
constexpr double kHybridShare = 0.5;
// A complete search that ran out of states on its lattice says nothing of a
// finer one: the contact lattice is refined twice over, up to this.
constexpr int kMaxContactRefinement = 20;
}  // namespace

PlanResult plan_portfolio(const core::Scenario& scenario, const PlannerOptions& options) {
  const auto start = StageClock::now();
  PlanResult total;
  PlannerOptions hybrid = options;
  hybrid.planner = PlannerKind::hybrid_astar;
  const double hybrid_budget_s = kHybridShare * options.time_budget_s;
  for (;;) {
    const double offset_s = seconds_since(start);
    hybrid.time_budget_s = std::max(0.0, hybrid_budget_s - offset_s);
    take_stage(total, plan_hybrid_astar(scenario, hybrid), offset_s);
    if (total.status != PlanStatus::no_path || hybrid.hybrid.contact_refinement * 2 > kMaxContactRefinement) break;
    hybrid.hybrid.contact_refinement *= 2;
  }
  if (total.status == PlanStatus::found) {
    total.stats.elapsed_s = seconds_since(start);
    return total;
  }
  PlannerOptions arrt = options;
  arrt.planner = PlannerKind::arrt;
  const double offset_s = seconds_since(start);
  arrt.time_budget_s = std::max(0.0, options.time_budget_s - offset_s);
  take_stage(total, plan_arrt(scenario, arrt), offset_s);
  total.stats.elapsed_s = seconds_since(start);
  return total;
}

}  // namespace parkstack::planner::detail
