#pragma once
// The quality mode's settings as one table (setting_table.hpp says what is made
// from it): refine after the first path, and charge each cusp.
#include <string>

#include "parkstack/planner/options.hpp"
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
    {"hybrid_refine_expansions", "--hybrid-refine-expansions",
     "Expansions of a Hybrid A* search run after the Accelerated RRT*'s path, whose path is kept when its "
     "manoeuvre (length + cusp penalty per cusp) is cheaper; 0: none (arrt only)",
     &PlannerOptions::hybrid_refine_expansions, 0, 1e9},
    {"polish_tries", "--polish-tries",
     "Tries of the waypoint polish after the optimisation: move one waypoint or join two by one RS path, "
     "kept when the manoeuvre is cheaper and collision-free; 0: none (every planner)",
     &PlannerOptions::polish_tries, 0, 1e9},
};

/// The quality mode as measured in docs/planner.md ("Quality mode"), the values of
/// experiments/planner/quality.json's arrt_quality_polish_goal_tree (a test holds
/// the two equal): `--quality` of plan, run and bench sets these, and flags given
/// with it override them.
inline void apply_quality_mode(PlannerOptions& o) {
  o.refine_iterations = 5000;
  o.cusp_penalty_m = 2.0;
  o.hybrid_refine_expansions = 100000;
  o.polish_tries = 3000;
  // The tight slots (docs/planner.md, "Completeness on tight slots"): found on every seed.
  o.arrt.goal_bias = 0.5;
  o.arrt.goal_tree = true;
}

/// The planner's mode where nothing says which: `plan`, `bench` and the experiments
/// plan in the paper's mode; `run` (the CLI's and Python's) in the quality mode.
enum class DefaultMode { paper, quality };

/// Whether a plan with nothing said of the mode gets apply_quality_mode: under
/// DefaultMode::quality, when the planner is arrt (the preset applies to it alone).
inline bool quality_by_default(DefaultMode mode, PlannerKind planner) {
  return mode == DefaultMode::quality && planner == PlannerKind::arrt;
}

/// The row of kQualitySettings with this key; nullptr when there is none.
inline const QualitySetting* quality_setting(const std::string& key) { return find_setting(kQualitySettings, key); }

/// A quality setting that does not apply, and why.
struct QualityConflict {
  const QualitySetting* setting = nullptr;  // nullptr: no conflict
  std::string problem;
};

/// What is wrong with the quality settings for this planner: refining and the
/// Hybrid A* stage follow the Accelerated RRT* (with the goal tree, its forward
/// tree goes on growing after the trees meet).
inline QualityConflict quality_conflict(const PlannerOptions& o) {
  const std::string not_arrt = std::string("applies to planner arrt only, not ") + to_string(o.planner);
  if (o.refine_iterations > 0 && o.planner != PlannerKind::arrt) return {quality_setting("refine_iterations"), not_arrt};
  if (o.hybrid_refine_expansions > 0 && o.planner != PlannerKind::arrt)
    return {quality_setting("hybrid_refine_expansions"), not_arrt};
  return {};
}

}  // namespace parkstack::planner
