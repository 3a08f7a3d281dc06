#pragma once
// What a plan returns: its status, path, cost and statistics.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "parkstack/core/path.hpp"
#include "parkstack/planner/optimize.hpp"
#include "parkstack/planner/options.hpp"

namespace parkstack::planner {

// no_path: a complete search (Hybrid A*) ran out of states within its budget.
enum class PlanStatus { found, timeout, invalid_start, invalid_goal, no_path };

struct PlanStats {
  std::int64_t iterations = 0;
  std::int64_t tree_size = 0;
  std::int64_t rs_solves = 0;
  std::int64_t collision_checks = 0;  // calls of the exact check: single poses, and boxes that hold a run of them
  std::optional<double> time_to_first_path_s;  // none when no path was found
  double elapsed_s = 0.0;
  // Some stage stopped because the wall clock (time_budget_s) ran out rather than
  // its iteration or expansion budget: the result may differ from run to run.
  bool stopped_by_clock = false;
};

struct PlanResult {
  PlanStatus status = PlanStatus::timeout;
  core::Path path;                    // after optimisation
  core::Path path_before_opt;
  std::vector<core::Pose> waypoints;  // the poses the path's RS pieces join
  PiecewisePath pieces;               // the path as RS pieces, what `path` samples (our planners)
  std::optional<double> cost_m;             // RS length after optimisation; none without a path
  std::optional<double> cost_before_opt_m;
  int cusps = 0;                            // changes of gear along the path
  PlanStats stats;
  std::vector<std::vector<core::Pose>> tree_edges;  // when record_tree
};

/// The metres of the result's path driven in reverse (its samples' chords).
double reverse_length_m(const core::Path& path);
/// The length of each stretch of the path driven in reverse, between two changes of
/// gear (its samples' chords; a forward sliver under kSliverM does not end one).
std::vector<double> reverse_stretches_m(const core::Path& path);
/// The cost a quality-mode plan minimises (manoeuvre_cost.hpp); none without a path.
std::optional<double> manoeuvre_cost_m(const PlanResult& result, const ManoeuvreCost& cost);

/// One line on why a result has no path, e.g. "timeout after 10.0 s, 1234 iterations".
std::string failure_reason(const PlanResult& result, const PlannerOptions& options);

const char* to_string(PlanStatus);

}  // namespace parkstack::planner
