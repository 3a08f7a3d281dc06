#pragma once
// Hybrid A* (Dolgov, Thrun, Montemerlo & Diebel 2008, "Practical Search
// Techniques in Path Planning for Autonomous Driving"): the industry's parking
// planner, as a baseline and an option beside the paper's Accelerated RRT*.
#include <limits>

#include "parkstack/core/scenario.hpp"
#include "parkstack/planner/options.hpp"
#include "parkstack/planner/result.hpp"
#include "budget.hpp"

namespace parkstack::planner::detail {

PlanResult plan_hybrid_astar(const core::Scenario& scenario, const PlannerOptions& options, const Budget& budget);

/// Which gears a search may drive in (HybridAstarOptions::forward_only is `forward`).
enum class SearchGears { both, forward_only, reverse_only };
/// What the forward approach's searches ask beyond the options (planner/src/forward_approach.hpp).
struct SearchLimits {
  // Only a path no dearer by the search's own cost is searched for: a node whose
  // g + h (a lower bound on any path through it) is above it is not expanded, and
  // the search ends with no_path when no other is left.
  double cost_bound_m = std::numeric_limits<double>::infinity();
  // One gear only: neither a primitive nor the shot to the goal in the other. Either
  // searches from init (from_tighter_end is for both gears) and is not optimised.
  SearchGears gears = SearchGears::both;
};
/// The search within the limits; the default limits are plan_hybrid_astar.
PlanResult plan_hybrid_astar_within(const core::Scenario& scenario, const PlannerOptions& options,
                                    const Budget& budget, const SearchLimits& limits);

}  // namespace parkstack::planner::detail
