#include "hybrid_stage.hpp"

#include <algorithm>

#include "hybrid_astar.hpp"
#include "stages.hpp"

namespace parkstack::planner::detail {

namespace {
constexpr int kMaxContactRefinement = 20;  // the finest contact lattice tried
}  // namespace

PlanResult plan_hybrid_stage(const core::Scenario& scenario, PlannerOptions hybrid) {
  const auto start = StageClock::now();
  const double budget_s = hybrid.time_budget_s;
  hybrid.planner = PlannerKind::hybrid_astar;
  PlanResult total;
  for (;;) {
    const double offset_s = seconds_since(start);
    hybrid.time_budget_s = std::max(0.0, budget_s - offset_s);
    take_stage(total, plan_hybrid_astar(scenario, hybrid), offset_s);
    if (total.status != PlanStatus::no_path || hybrid.hybrid.contact_refinement * 2 > kMaxContactRefinement) break;
    hybrid.hybrid.contact_refinement *= 2;
  }
  total.stats.elapsed_s = seconds_since(start);
  return total;
}

}  // namespace parkstack::planner::detail
