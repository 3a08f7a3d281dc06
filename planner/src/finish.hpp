#pragma once
// What every planner does with its first (or best) path: optimise it and fill the result.
#include <limits>
#include <vector>

#include "parkstack/planner/optimize.hpp"
#include "parkstack/core/scenario.hpp"
#include "parkstack/planner/options.hpp"
#include "parkstack/planner/result.hpp"

namespace parkstack::planner::detail {

inline PiecewisePath optimized(const PiecewisePath& found, const PlannerOptions& o, MotionChecker& motion) {
  PiecewisePath best = found;
  switch (o.opt) {
    case Optimization::dijkstra: best = optimize_dijkstra(found, motion, o.manoeuvre_cost()); break;
    case Optimization::smart: best = optimize_smart(found, motion); break;
    case Optimization::none: break;
  }
  // Quality mode: then the waypoint polish.
  if (o.polish_tries > 0) best = polish(best, motion, o.polish_tries, o.manoeuvre_cost(), o.seed);
  return best;
}

/// The result's path becomes `best`: its cost, cusps, samples, waypoints and pieces.
inline void set_path(PlanResult& result, const PiecewisePath& best, const PlannerOptions& o, const MotionChecker& motion) {
  result.status = PlanStatus::found;
  result.cost_m = cost(best);
  result.cusps = cusps(best);
  result.path = to_path(best, motion.rs(), o.path_step_m);
  result.waypoints.clear();
  for (const auto& piece : best) result.waypoints.push_back(piece.start);
  if (!best.empty()) result.waypoints.push_back(end_pose(best, motion.rs()));
  result.pieces = best;
}

/// Fills the result from the path found and the path optimised from it.
inline void finish_optimized(PlanResult& result, const PiecewisePath& found, const PiecewisePath& best,
                             const PlannerOptions& o, const MotionChecker& motion) {
  result.cost_before_opt_m = cost(found);
  result.path_before_opt = to_path(found, motion.rs(), o.path_step_m);
  set_path(result, best, o, motion);
}

inline void finish_found(PlanResult& result, const PiecewisePath& found, const PlannerOptions& o,
                         MotionChecker& motion) {
  finish_optimized(result, found, optimized(found, o, motion), o, motion);
}

/// Of several paths found (quality mode: the first and the cheapest of the refined tree),
/// the one cheapest after optimisation (and polish): optimising a longer path can end shorter.
inline void finish_best_of(PlanResult& result, const std::vector<PiecewisePath>& candidates, const PlannerOptions& o,
                           MotionChecker& motion) {
  std::size_t pick = 0;
  PiecewisePath best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    PiecewisePath p = optimized(candidates[i], o, motion);
    const double c = manoeuvre_cost(p, o.manoeuvre_cost());
    if (c < best_cost) pick = i, best = std::move(p), best_cost = c;
  }
  finish_optimized(result, candidates[pick], best, o, motion);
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
