#include "portfolio.hpp"

#include "arrt.hpp"
#include "hybrid_stage.hpp"
#include "stages.hpp"

namespace parkstack::planner::detail {

namespace {
// Hybrid A* gets this share of the time budget: where it finds a path at all it
// mostly does so in well under it, and where it crawls (a long corridor) the
// sampling planner needs the rest.
constexpr double kHybridShare = 0.5;
}  // namespace

PlanResult plan_portfolio(const core::Scenario& scenario, const PlannerOptions& options, const Budget& budget) {
  const auto start = StageClock::now();
  PlanResult total = plan_hybrid_stage(scenario, options, budget.share(kHybridShare));
  if (total.status == PlanStatus::found) {
    total.stats.elapsed_s = seconds_since(start);
    return total;
  }
  PlannerOptions arrt = options;
  arrt.planner = PlannerKind::arrt;
  const double offset_s = seconds_since(start);
  take_stage(total, plan_arrt(scenario, arrt, budget.rest()), offset_s);
  total.stats.elapsed_s = seconds_since(start);
  return total;
}

}  // namespace parkstack::planner::detail
