#pragma once
// Path optimisation after the first path is found: the paper's Algorithm 3
// (Dijkstra over cusp nodes) and RRT*-Smart's path optimisation (Islam et al. 2012).
// Both take and return a collision-free piecewise path and never return a costlier one.
#include <cstdint>
#include <vector>

#include "parkstack/core/path.hpp"
#include "parkstack/planner/motion.hpp"

namespace parkstack::planner {

using PiecewisePath = std::vector<Piece>;

double cost(const PiecewisePath& path);
/// The changes of gear along the path, inside pieces and between them.
int cusps(const PiecewisePath& path);
/// The metres driven in reverse along the path.
double reverse_length(const PiecewisePath& path);
/// The manoeuvre's cost of the path (manoeuvre_cost.hpp): what quality mode minimises.
double manoeuvre_cost(const PiecewisePath& path, const ManoeuvreCost& cost);

/// A place along a path: a piece and the arc length into it.
struct PathPlace {
  std::size_t piece = 0;
  double along_m = 0.0;
};
/// A stretch driven in reverse between two changes of gear: where it begins and ends,
/// and its length. A forward sliver under kSliverM does not end one (an RS word can
/// carry one; the car does not change gear for it, nor is its length counted).
struct ReverseStretch {
  PathPlace first, last;
  double length_m = 0.0;
};
inline constexpr double kSliverM = 1e-3;
/// The path's reverse stretches, in order.
std::vector<ReverseStretch> reverse_stretches(const PiecewisePath& path);
/// The place reverse_m metres of reversing into the stretch (0 <= reverse_m <= its length).
PathPlace place_in_stretch(const PiecewisePath& path, const ReverseStretch& stretch, double reverse_m);
/// The end pose of the last piece (or of nothing: an empty path has none).
core::Pose end_pose(const PiecewisePath& path, const ReedsShepp& rs);
/// Splits every piece at its inner cusps, so that each piece runs in one direction.
PiecewisePath split_at_cusps(const PiecewisePath& path, const ReedsShepp& rs);
/// The path driven backwards: the pieces in reverse order, each from its end,
/// its segments reversed and their directions flipped (the same poses, cost and checks).
PiecewisePath reversed(const PiecewisePath& path, const ReedsShepp& rs);
/// Samples the whole path at most step_m apart (cusps carry both directions).
core::Path to_path(const PiecewisePath& path, const ReedsShepp& rs, double step_m);

/// Algorithm 3: tips are init, every cusp and the goal; Dijkstra finds the
/// cheapest chain of collision-free RS shortcuts between tips, where the
/// original stretch between consecutive tips is always one of the options.
/// With a manoeuvre cost (not in the paper) a chain costs that (its reverse metres
/// weighted, and with a cusp penalty a state is a tip and the gear it was reached
/// in, the penalty charged per cusp), and each shortcut is the cheapest RS word by
/// that cost (ReedsShepp::solve_cheapest); with the length alone, the paper's
/// algorithm exactly.
PiecewisePath optimize_dijkstra(const PiecewisePath& path, MotionChecker& motion, const ManoeuvreCost& cost = {});
/// The waypoint polish (not in the paper): a local search after OMPL's
/// PathSimplifier (Sucan, Moll & Kavraki 2012, perturbPath and shortcutPath).
/// The path is cut at its cusps and into pieces of at most a metre; each try
/// either moves one waypoint (a normal step in x, y and heading whose spread
/// shrinks from 0.5 m to 2 cm over the tries) or joins two waypoints by one RS
/// path, the pieces it changes solved for the cheapest word with the cusp
/// penalty (ReedsShepp::solve_cheapest). A try is kept when the manoeuvre
/// (manoeuvre_cost.hpp) is cheaper and the changed pieces are
/// collision-free. Same path and seed, the same answer; never a costlier path;
/// the start and end poses stay.
PiecewisePath polish(const PiecewisePath& path, MotionChecker& motion, int tries, const ManoeuvreCost& cost,
                     std::uint64_t seed);
/// RRT*-Smart: from the goal back, join each node to the earliest node before
/// it that has a collision-free RS connection no costlier than the path between them.
PiecewisePath optimize_smart(const PiecewisePath& path, MotionChecker& motion);

}  // namespace parkstack::planner
