#pragma once
// The quality mode's settings as one table (setting_table.hpp says what is made
// from it): refine after the first path, and charge each cusp.
#include <string>

#include "parkstack/planner/plan.hpp"
#include "parkstack/planner/setting_table.hpp"

namespace parkstack::planner {

using QualitySetting = Setting<PlannerOptions>;

inline const QualitySetting kQualitySettings[] = {
    {"refine_iterations", "--refine-iterations",
     "Iterations of improvement after the first path; 0: stop at the first path, the paper's mode (arrt only)",
     &PlannerOptions::refine_iterations, 0, 1e9},
    {"cusp_penalty_m", "--cusp-penalty",
     "Metres charged per cusp when choosing the best path and in the Dijkstra optimisation; 0: length only",
     &PlannerOptions::cusp_penalty_m, 0.0, 1000.0},
};

/// The row of kQualitySettings with this key; nullptr when there is none.
inline const QualitySetting* quality_setting(const std::string& key) { return find_setting(kQualitySettings, key); }

/// What is wrong with the quality settings for this planner ("" when nothing): refining
/// needs the Accelerated RRT* with one tree (the planners that grow a tree it can go on growing).
inline std::string quality_conflict(const PlannerOptions& o) {
  if (o.refine_iterations > 0 && o.planner != PlannerKind::arrt)
    return std::string("applies to planner arrt only, not ") + to_string(o.planner);
  if (o.refine_iterations > 0 && o.arrt.goal_tree) return "does not apply with goal_tree (the two trees stop when they meet)";
  return "";
}

}  // namespace parkstack::planner
