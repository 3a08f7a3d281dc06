#include "hybrid_stage.hpp"

#include "hybrid_astar.hpp"
#include "stages.hpp"

namespace parkstack::planner::detail {

namespace {
constexpr int kMaxContactRefinement = 20;  // the finest contact lattice tried
}  // namespace

PlanResult plan_hybrid_stage(const core::Scenario& scenario, PlannerOptions hybrid, const Budget& budget) {
  const auto start = StageClock::now();
  hybrid.planner = PlannerKind::hybrid_astar;
  PlanResult total;
  for (;;) {
    const double offset_s = seconds_since(start);
    take_stage(total, plan_hybrid_astar(scenario, hybrid, budget.rest()), offset_s);
    if (total.status != PlanStatus::no_path || hybrid.hybrid.contact_refinement * 2 > kMaxContactRefinement) break;
    hybrid.hybrid.contact_refinement *= 2;
  }
  total.stats.elapsed_s = seconds_since(start);
  return total;
}

}  // namespace parkstack::planner::detail
