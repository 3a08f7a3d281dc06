#include "portfolio.hpp"

#include <algorithm>
#include <chrono>

#include "arrt.hpp"
#include "hybrid_astar.hpp"

namespace parkstack::planner::detail {

namespace {
using Clock = std::chrono::steady_clock;

// Hybrid A* gets this share of the time budget: where it finds a path at all it
// mostly does so in well under it, and where it crawls (a long corridor) the
// sampling planner needs the rest.
constexpr double kHybridShare = 0.5;
// A complete search that ran out of states on its lattice says nothing of a
// finer one: the contact lattice is refined twice over, up to this.
constexpr int kMaxContactRefinement = 20;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// The stages' work adds up; the last stage's path, status and tree are the answer.
void add_stage(PlanResult& total, PlanResult stage, double offset_s) {
  const PlanStats before = total.stats;
  const bool first_found = !before.time_to_first_path_s && stage.stats.time_to_first_path_s;
  total.status = stage.status;
  total.path = std::move(stage.path);
  total.path_before_opt = std::move(stage.path_before_opt);
  total.waypoints = std::move(stage.waypoints);
  total.cost_m = stage.cost_m;
  total.cost_before_opt_m = stage.cost_before_opt_m;
  total.cusps = stage.cusps;
  total.tree_edges = std::move(stage.tree_edges);
  total.stats = stage.stats;
  total.stats.iterations += before.iterations;
  total.stats.rs_solves += before.rs_solves;
  total.stats.collision_checks += before.collision_checks;
  total.stats.time_to_first_path_s =
      first_found ? std::optional<double>(offset_s + *stage.stats.time_to_first_path_s) : before.time_to_first_path_s;
}
}  // namespace

PlanResult plan_portfolio(const core::Scenario& scenario, const PlannerOptions& options) {
  const auto start = Clock::now();
  PlanResult total;
  PlannerOptions hybrid = options;
  hybrid.planner = PlannerKind::hybrid_astar;
  const double hybrid_budget_s = kHybridShare * options.time_budget_s;
  for (;;) {
    const double offset_s = seconds_since(start);
    hybrid.time_budget_s = std::max(0.0, hybrid_budget_s - offset_s);
    add_stage(total, plan_hybrid_astar(scenario, hybrid), offset_s);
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
  add_stage(total, plan_arrt(scenario, arrt), offset_s);
  total.stats.elapsed_s = seconds_since(start);
  return total;
}

}  // namespace parkstack::planner::detail
