#include "parkstack/planner/plan.hpp"

#include <algorithm>
#include <cstdio>

#include "arrt.hpp"
#include "finish.hpp"
#include "forward_approach.hpp"
#include "hybrid_astar.hpp"
#include "hybrid_refine.hpp"
#include "ompl_baselines.hpp"
#include "portfolio.hpp"

namespace parkstack::planner {

PlanResult plan(const core::Scenario& scenario, const PlannerOptions& requested) {
  const detail::Budget budget = detail::Budget::of(requested, detail::Budget::Clock::now());
  // The path must end within the scenario's own goal tolerance too.
  PlannerOptions options = requested;
  options.goal_dist_m = std::min(options.goal_dist_m, scenario.goal_tolerance.position_m);
  options.goal_angle_rad = std::min(options.goal_angle_rad, scenario.goal_tolerance.heading_rad);
  PlanResult result;
  {
    MotionChecker motion(scenario, options.sweep_step_m, options.rs);
    if (!motion.pose_free(scenario.init)) {
      result.status = PlanStatus::invalid_start;
      return result;
    }
    if (!motion.pose_free(scenario.goal)) {
      result.status = PlanStatus::invalid_goal;
      return result;
    }
    if (core::distance(scenario.init, scenario.goal) < options.goal_dist_m &&
        core::heading_difference(scenario.init.heading, scenario.goal.heading) < options.goal_angle_rad) {
      // Already there: the path is the single RS piece to the exact goal.
      const RsPath rs = motion.solve(scenario.init, scenario.goal);
      if (motion.piece_free(scenario.init, rs)) {
        detail::finish_found(result, {{scenario.init, rs}}, options, motion);
        result.stats.time_to_first_path_s = 0.0;
        return result;
      }
    }
  }
  switch (options.planner) {
    case PlannerKind::arrt: {
      PlanResult arrt = options.hybrid_refine_expansions > 0 ? detail::plan_arrt_then_hybrid(scenario, options, budget)
                                                             : detail::plan_arrt(scenario, options, budget);
      detail::take_forward_approaches(scenario, options, budget, arrt);
      return arrt;
    }
    case PlannerKind::hybrid_astar: return detail::plan_hybrid_astar(scenario, options, budget);
    case PlannerKind::portfolio: return detail::plan_portfolio(scenario, options, budget);
    default: return detail::plan_ompl(scenario, options, budget);
  }
}

}  // namespace parkstack::planner
