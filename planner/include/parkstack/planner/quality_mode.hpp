#pragma once
// The quality mode (not in the paper): refine after the first path, charge each
// cusp, a Hybrid A* stage and the waypoint polish. A preset of rows of the
// planner settings table (planner_settings.hpp), not a row itself.
#include "parkstack/planner/options.hpp"

namespace parkstack::planner {

/// The quality mode as measured in docs/planner.md ("Quality mode"), the values of
/// experiments/planner/quality.json's arrt_quality_polish_goal_tree (a test holds
/// the two equal): `--quality` of plan, run and bench and "quality": true set these,
/// and settings given with it override them.
inline void apply_quality_mode(PlannerOptions& o) {
  o.refine_iterations = 5000;
  o.cusp_penalty_m = 2.0;
  // A metre in reverse costs two (Nav2's reverse_penalty): on the three-aisle lots
  // the longest reverse stretch fell from 86 m to 7 m, at the same length
  // (docs/closed_loop.md, "How the car drives"). The plan-only tables of docs/planner.md
  // were measured before it, at 1 (`--quality --reverse-factor 1` reproduces them).
  o.reverse_factor = 2.0;
  // Beyond 9.5 m a metre in reverse costs ten (2 + 8): a forward approach up to ten
  // times as long as the reverse it saves wins, so that whether a forward way is found
  // decides, not its price (issue 30: no reverse over 10 m unless no forward way
  // exists; docs/closed_loop.md, "The forward approach").
  o.long_reverse_penalty = 8.0;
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

}  // namespace parkstack::planner
