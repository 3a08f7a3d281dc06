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

/// A tree edge as drawn: poses at most 0.25 m apart along it.
inline std::vector<core::Pose> edge_polyline(const ReedsShepp& rs, const core::Pose& from, const RsPath& edge) {
  std::vector<core::PathPoint> points;
  rs.sample(from, edge, 0.25, points);
  std::vector<core::Pose> line;
  for (const auto& p : points) line.push_back(p.pose);
  return line;
}

/// The counters every planner reports from its motion checker.
inline void record_counters(PlanResult& result, const MotionChecker& motion, double elapsed_s) {
  result.stats.rs_solves = motion.rs_solves();
  result.stats.collision_checks = motion.collision_checks();
  result.stats.elapsed_s = elapsed_s;
}

}  // namespace parkstack::planner::detail
