#pragma once
// What a plan is asked to do: the planner, its settings and its budget, and the
// names of the choices (planner_settings.hpp makes every surface from them).
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "parkstack/planner/manoeuvre_cost.hpp"
#include "parkstack/planner/reeds_shepp.hpp"

namespace parkstack::planner {

// portfolio: Hybrid A*, then the Accelerated RRT* with what is left of the
// budget (planner/src/portfolio.hpp); it takes both planners' settings.
enum class PlannerKind { arrt, ompl_rrtconnect, ompl_rrtstar, ompl_informed_rrtstar, ompl_bitstar, hybrid_astar, portfolio };
enum class NearestNeighbor { euclidean, reeds_shepp, reeds_shepp_same_heading };
enum class Optimization { dijkstra, smart, none };

/// The settings only the Accelerated RRT* has: kept apart so that an OMPL
/// planner never silently ignores one (the CLI rejects them with --planner ompl-*).
struct ArrtOptions {
  NearestNeighbor nn = NearestNeighbor::euclidean;
  // Measured on the paper's scenario (docs/planner.md): 1 m spacing and a
  // near radius capped at the same 1 m give the shortest time to the first path.
  double node_spacing_m = 1.0;     // arc length between the new nodes of one Steer
  double near_radius_max_m = 1.0;  // eta: the cap of the RRT* near radius
  double iy_step_m = 0.5;          // IYSTEP of the y-bucketed index
  // Reeds-Shepp nearest neighbour: solve every node (the paper's search) rather
  // than skip those whose lower bound cannot win. Same result, slower.
  bool nn_brute_force = false;
  // Not in the paper: the fraction of samples drawn near the goal instead of
  // uniformly (position within about a car length, heading within about
  // 0.3 rad of the goal's). 0 is the paper's sampling.
  double goal_bias = 0.0;
  // Not in the paper (its future work): grow a second tree from the goal and
  // join the two with RS paths. false is the paper's single tree.
  bool goal_tree = false;
  bool operator==(const ArrtOptions&) const = default;
};

/// The settings only Hybrid A* has (Dolgov, Thrun, Montemerlo & Diebel 2008,
/// "Practical Search Techniques in Path Planning for Autonomous Driving").
/// Penalties after Nav2's Smac Hybrid-A*; docs/planner.md says what differs.
struct HybridAstarOptions {
  int heading_bins = 72;            // heading cells over a full turn
  double cell_size_m = 0.1;         // x and y cell of the search (measured: docs/planner.md)
  // Where a primitive is blocked, short primitives and the blocked ones' free
  // parts search on a lattice this many times finer in x, y and heading (not
  // in Dolgov or Nav2: docs/planner.md). 1: on the same lattice.
  int contact_refinement = 5;
  double reverse_penalty = 2.0;     // cost multiplier of driving in reverse (Nav2: 2.0)
  double turn_penalty = 1.2;        // cost multiplier of driving on an arc (Nav2's non-straight: 1.2)
  double steer_change_penalty_m = 0.0;  // added when the steering changes (Nav2's change: 0)
  double gear_change_penalty_m = 1.0;   // added at every change of direction (a cusp)
  // The RS shot to the goal is tried every max(1, h / (ratio x cell)) expansions,
  // h the heuristic in metres: every expansion near the goal (Nav2: 3.5).
  double analytic_ratio = 3.5;
  double heuristic_cell_m = 0.25;   // cell of the 2D obstacle-distance grid
  // f = g + weight x h (Pohl's weighted A*, 1970): the search floods less of the
  // space its heuristic underrates, for a path at most about weight times the
  // cheapest (the grid bound is itself an estimate). 1: plain A*. 1.2: measured on
  // car parks and every shipped scenario (docs/planner.md, "Weighted A*").
  double heuristic_weight = 1.2;
  // Start the search at whichever of init and goal has less clearance, from
  // the goal driving the path backwards (measured: docs/planner.md); false
  // always searches from init, as Nav2 does.
  bool from_tighter_end = true;
  // Drive forward only: no reverse primitive and no RS shot with a reverse
  // segment, searching from init, the path not optimised (issue 30's check
  // that a long reverse was needed: experiments/manoeuvre/forward_check.py).
  bool forward_only = false;
  bool operator==(const HybridAstarOptions&) const = default;
};

/// Settings every planner takes. The optimisation applies to every planner's path.
struct PlannerOptions {
  PlannerKind planner = PlannerKind::arrt;
  Optimization opt = Optimization::dijkstra;
  std::uint64_t seed = 1;
  double time_budget_s = 10.0;               // the paper's TMAX
  std::optional<std::int64_t> max_iterations; // a deterministic budget
  bool anytime = false;                       // keep improving after the first path
  // Quality mode (not in the paper; quality_settings.hpp): after the first path, go on
  // improving for this many iterations, then optimise the best path found. An
  // iteration count, not a time, so that a seed gives the same path. 0: stop at the
  // first path (the paper's mode). Accelerated RRT* only.
  int refine_iterations = 0;
  // Charged per cusp (a change of gear) on top of the length, when the best of the
  // paths found is chosen and by the Dijkstra optimisation (m). 0: the paper's cost, length only.
  double cusp_penalty_m = 0.0;
  // A metre in reverse costs this many metres of the manoeuvre (manoeuvre_cost.hpp), when
  // the best of the paths found is chosen, by the Dijkstra optimisation and the polish,
  // and by the quality mode's Hybrid A* stage. 1: the paper's cost.
  double reverse_factor = 1.0;
  // Quality mode (issue 30): a reverse stretch longer than long_reverse_m is replaced by a
  // forward approach where a forward-only search finds one and the manoeuvre, with
  // long_reverse_penalty charged per metre beyond long_reverse_m, is cheaper
  // (planner/src/forward_approach.hpp). 0: none, the paper's mode. Accelerated RRT* only.
  double long_reverse_m = ManoeuvreCost{}.long_reverse_m;
  double long_reverse_penalty = 0.0;
  /// The manoeuvre's cost as the optimisers and the choice of the best path weigh it.
  ManoeuvreCost manoeuvre_cost() const { return {cusp_penalty_m, reverse_factor, long_reverse_m, 0.0}; }
  /// The same with the long reverse charged: the forward approach's choice.
  ManoeuvreCost manoeuvre_cost_with_long_reverse() const {
    return {cusp_penalty_m, reverse_factor, long_reverse_m, long_reverse_penalty};
  }
  // Quality mode: after the Accelerated RRT*, a Hybrid A* search of at most this many
  // expansions (within what is left of the time budget); the cheaper manoeuvre of the
  // two is the answer. 0: none. Accelerated RRT* only.
  int hybrid_refine_expansions = 0;
  // Quality mode: tries of the waypoint polish (optimize.hpp's polish()) on the path
  // after its optimisation, seeded from `seed`. 0: none. Every planner.
  int polish_tries = 0;
  double goal_dist_m = 0.05;                  // GFDIST
  double goal_angle_rad = std::numbers::pi / 32.0;  // GFANGLE
  double sweep_step_m = 0.02;    // most a footprint corner moves between checked poses
  double path_step_m = 0.05;     // spacing of the returned path's samples
  bool record_tree = false;      // return the tree's edges as polylines
  // The Reeds-Shepp solver of every steer, cost and check (ours is 5-7x faster per call;
  // OMPL's own planners keep OMPL's state space inside).
  RsSolver rs = RsSolver::ours;
  ArrtOptions arrt;              // used by PlannerKind::arrt and portfolio only
  HybridAstarOptions hybrid;     // used by PlannerKind::hybrid_astar and portfolio only
};

/// Whether a planner takes the Accelerated RRT*'s settings, and Hybrid A*'s.
constexpr bool takes_arrt_settings(PlannerKind k) { return k == PlannerKind::arrt || k == PlannerKind::portfolio; }
constexpr bool takes_hybrid_settings(PlannerKind k) {
  return k == PlannerKind::hybrid_astar || k == PlannerKind::portfolio;
}

const char* to_string(PlannerKind);
const char* to_string(NearestNeighbor);
const char* to_string(Optimization);
const char* to_string(RsSolver);
/// Every name, in table order (for help texts and errors).
std::vector<std::string> planner_names();
std::vector<std::string> nn_names();
std::vector<std::string> opt_names();
std::vector<std::string> rs_names();
/// Parse a name as used on the command line; nullopt when unknown.
std::optional<PlannerKind> parse_planner(const std::string&);
std::optional<NearestNeighbor> parse_nn(const std::string&);
std::optional<Optimization> parse_opt(const std::string&);
std::optional<RsSolver> parse_rs(const std::string&);

}  // namespace parkstack::planner
