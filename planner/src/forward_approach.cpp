#include "forward_approach.hpp"

#include <optional>

#include "finish.hpp"
#include "parkstack/planner/dubins.hpp"
#include "hybrid_astar.hpp"
#include "stages.hpp"

namespace parkstack::planner::detail {

namespace {
// The forward search's lattice: coarser than the quality stage's (0.1 m, 72 bins),
// since a forward way runs along open aisles for tens of metres and a search that
// finds none explores all its count allows.
constexpr double kCellM = 0.3;
constexpr int kHeadingBins = 36;
// The polish of a forward way: a kilometre a cusp and a reverse metre, so that no
// join that reverses, even by a sliver, is cheaper than the forward way it would
// replace. (The search's own shot needs no cusp charge: it refuses any word that reverses.)
constexpr ManoeuvreCost kForwardPolish{1000.0, 1000.0};

// A forward-only Hybrid A* on the length alone (no arc, steering or reverse charge:
// the choice is made by the charged manoeuvre cost), its path polished forward only;
// one_gear_way asks it for one gear of its own choosing.
PlannerOptions forward_search(const PlannerOptions& o) {
  PlannerOptions f = o;
  f.planner = PlannerKind::hybrid_astar;
  f.hybrid = HybridAstarOptions{};
  f.hybrid.forward_only = true;
  f.hybrid.cell_size_m = kCellM;
  f.hybrid.heading_bins = kHeadingBins;
  f.hybrid.turn_penalty = 1.0;
  f.hybrid.reverse_penalty = 1.0;  // a whole route in reverse searched by its length too
  f.hybrid.heuristic_weight = kQualitySearchWeight;
  f.opt = Optimization::none;
  f.polish_tries = 0;
  f.hybrid_refine_expansions = 0;
  f.long_reverse_penalty = 0.0;
  f.record_tree = false;
  return f;
}

core::Pose pose_of(const PiecewisePath& path, PathPlace at, const ReedsShepp& rs) {
  return rs.pose_at(path[at.piece].start, path[at.piece].rs, at.along_m);
}

// The path up to a place, and the path from it.
PiecewisePath before(const PiecewisePath& path, PathPlace at) {
  PiecewisePath out(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(at.piece));
  if (at.along_m > 0.0) out.push_back({path[at.piece].start, sub_path(path[at.piece].rs, 0.0, at.along_m)});
  return out;
}
PiecewisePath after(const PiecewisePath& path, PathPlace at, const ReedsShepp& rs) {
  PiecewisePath out;
  const Piece& p = path[at.piece];
  if (at.along_m < p.rs.length_m) out.push_back({pose_of(path, at, rs), sub_path(p.rs, at.along_m, p.rs.length_m)});
  out.insert(out.end(), path.begin() + static_cast<std::ptrdiff_t>(at.piece) + 1, path.end());
  return out;
}
// The longest way in one gear that could still be cheaper than best_cost: forward a
// metre costs one; in reverse the cost (reverse_factor a metre, and long_reverse_penalty
// more beyond long_reverse_m) grows with the length, and this is where it reaches best_cost.
double longest_worth_m(const ManoeuvreCost& c, double best_cost, bool in_reverse) {
  if (!in_reverse) return best_cost;
  const double within = best_cost / c.reverse_factor;
  if (within <= c.long_reverse_m || c.long_reverse_penalty <= 0.0) return within;
  return (best_cost + c.long_reverse_penalty * c.long_reverse_m) / (c.reverse_factor + c.long_reverse_penalty);
}

// The whole route in one gear, no longer than longest_m, or none where the search
// finds none within that length and its count. Both search from the goal, the tight
// end, where a bay that cannot be left in the gear is exhausted in a few expansions:
// a way forward is a way from the goal in reverse driven backwards, a way in reverse
// one from the goal forward. The way forward is polished (joins that stay forward)
// before it is turned round for a way in reverse.
std::optional<PiecewisePath> one_gear_way(const core::Scenario& scenario, const PlannerOptions& options,
                                          const PlannerOptions& search, const Budget& budget, bool in_reverse,
                                          double longest_m, MotionChecker& motion, PlanStats& stats,
                                          StageClock::time_point start) {
  core::Scenario from_goal = scenario;
  std::swap(from_goal.init, from_goal.goal);
  // The forward-moving version's lower bound: Dubins from where it starts.
  const core::Pose& a = in_reverse ? scenario.goal : scenario.init;
  const core::Pose& b = in_reverse ? scenario.init : scenario.goal;
  if (dubins_length(a, b, scenario.car.min_turning_radius) > longest_m) return std::nullopt;
  PlannerOptions one_gear = search;
  one_gear.hybrid.forward_only = false;  // the limits say which gear
  const SearchLimits limits{longest_m, in_reverse ? SearchGears::forward_only : SearchGears::reverse_only};
  PlanResult way = plan_hybrid_astar_within(from_goal, one_gear, budget, limits);
  add_stage_work(stats, way.stats, seconds_since(start));
  if (way.status != PlanStatus::found) return std::nullopt;
  const ReedsShepp& rs = motion.rs();
  PiecewisePath forward = in_reverse ? way.pieces : reversed(way.pieces, rs);
  if (!in_reverse) forward.front().start = scenario.init;  // exactly, not as the last piece's end computes it
  forward = polish(forward, motion, options.polish_tries, kForwardPolish, options.seed);
  if (!in_reverse) return forward;
  PiecewisePath back = reversed(forward, rs);
  back.front().start = scenario.init;
  return back;
}
}  // namespace

void take_forward_approaches(const core::Scenario& scenario, const PlannerOptions& options, const Budget& budget,
                             PlanResult& result) {
  if (options.long_reverse_penalty <= 0.0 || result.status != PlanStatus::found || result.pieces.empty()) return;
  const auto start = StageClock::now();
  MotionChecker motion(scenario, options.sweep_step_m, options.rs);
  const ReedsShepp& rs = motion.rs();
  const ManoeuvreCost charged = options.manoeuvre_cost_with_long_reverse();
  const PlannerOptions forward = forward_search(options);
  const Budget searches = budget.rest().counting(
      options.hybrid_refine_expansions > 0 ? std::optional<std::int64_t>(options.hybrid_refine_expansions)
                                           : options.max_iterations);
  PiecewisePath best = result.pieces;
  double best_cost = manoeuvre_cost(best, charged);
  bool changed = false;
  // First the whole route in one gear, where that is cheaper: a nose-in way to a bay,
  // or one reverse into a slot beside the start, which the tree and its polish,
  // refining a path with changes of gear, do not reach.
  for (const bool in_reverse : {false, true}) {
    const auto way = one_gear_way(scenario, options, forward, searches, in_reverse,
                                  longest_worth_m(charged, best_cost, in_reverse), motion, result.stats, start);
    if (!way) continue;
    const double c = manoeuvre_cost(*way, charged);
    if (c < best_cost) best = *way, best_cost = c, changed = true;
  }
  const std::vector<ReverseStretch> stretches = reverse_stretches(best);
  // From the last stretch back: a splice changes the path only from its own
  // stretch on, so the places of the stretches before it stay where they were.
  for (auto s = stretches.rbegin(); s != stretches.rend(); ++s) {
    if (s->length_m <= options.long_reverse_m) continue;
    const PathPlace p = place_in_stretch(best, *s, s->length_m - options.long_reverse_m);
    core::Scenario leg = scenario;
    leg.init = pose_of(best, s->first, rs);
    leg.goal = pose_of(best, p, rs);
    PlanResult way = plan_hybrid_astar(leg, forward, searches);
    add_stage_work(result.stats, way.stats, seconds_since(start));
    if (way.status != PlanStatus::found) continue;
    // The lattice path's zigzags (a change of primitive every few decimetres, each a change
    // of curvature the car slows for) polished out by joins that stay forward.
    const PiecewisePath smooth = polish(way.pieces, motion, options.polish_tries, kForwardPolish, options.seed);
    PiecewisePath candidate = before(best, s->first);
    candidate.insert(candidate.end(), smooth.begin(), smooth.end());
    const PiecewisePath rest = after(best, p, rs);
    candidate.insert(candidate.end(), rest.begin(), rest.end());
    const double c = manoeuvre_cost(candidate, charged);
    if (c < best_cost) best = std::move(candidate), best_cost = c, changed = true;
  }
  if (changed) set_path(result, best, options, motion);
  result.stats.elapsed_s += seconds_since(start);
}

}  // namespace parkstack::planner::detail
