#pragma once
// What every planner does with its first (or best) path: optimise it and fill the result.
#include "parkstack/planner/optimize.hpp"
#include "parkstack/planner/plan.hpp"

namespace parkstack::planner::detail {

inline void finish_found(PlanResult& result, const PiecewisePath& found, const PlannerOptions& o,
                         MotionChecker& motion) {
  PiecewisePath best = found;
  switch (o.opt) {
    case Optimization::dijkstra: best = optimize_dijkstra(found, motion); break;
    case Optimization::smart: best = optimize_smart(found, motion); break;
    case Optimization::none: break;
  }
  result.status = PlanStatus::found;
  result.cost_before_opt_m = cost(found);
  result.cost_m = cost(best);
  result.path_before_opt = to_path(found, motion.rs(), o.path_step_m);
  result.path = to_path(best, motion.rs(), o.path_step_m);
  result.waypoints.clear();
  for (const auto& piece : best) result.waypoints.push_back(piece.start);
  if (!best.empty()) result.waypoints.push_back(end_pose(best, motion.rs()));
}

}  // namespace parkstack::planner::detail
