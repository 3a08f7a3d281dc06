// Hybrid A*: A* over (x, y, heading) cells, each node keeping the continuous
// pose it was reached at, so that the path is a chain of exact arcs and lines.
// Successors are the six primitives full left, straight and full right, forward
// and reverse, each long enough to leave its cell and to turn one heading cell.
// By default the search starts at whichever of init and goal has less
// clearance (the goal in a slot: then the path is driven backwards): the tight
// end is where a search should start, since the end it arrives at last is
// reached only after flooding the open space its heuristic underrates.
// The heuristic is the larger of the obstacle-free RS length and the 2D grid
// distance around the obstacles; an RS shot to the goal, tried more often as
// the goal nears, ends the search. Which of Nav2's and Autoware's choices are
// taken: docs/planner.md, "Hybrid A*".
#include "hybrid_astar.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <queue>

#include "cell_map.hpp"
#include "chunked_vector.hpp"
#include "finish.hpp"
#include "parkstack/planner/dubins.hpp"
#include "parkstack/planner/obstacle_distance_grid.hpp"

namespace parkstack::planner::detail {

namespace {

using Clock = std::chrono::steady_clock;
using NodeId = std::int32_t;

// A search cell: (x, y, heading) indices on the coarse lattice, or on the fine
// one that holds the poses reached by short or shortened primitives. The bounds'
// extent (at most 1e4 m, scenarios' validate) over the finest cell the settings
// allow (1e-4 m) is 1e8 cells: int32 holds every index, and twice every heading's.
struct Cell {
  std::int32_t x, y;
  std::int32_t heading_fine;  // 2 x the heading index, + 1 on the fine lattice
  bool operator==(const Cell&) const = default;
};
struct CellHash {
  std::size_t operator()(const Cell& c) const {
    std::uint64_t h = static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x)) * 0x9e3779b97f4a7c15ULL;
    h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.y)) + 0x7f4a7c159e3779b9ULL + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.heading_fine)) + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};
// What the search keeps of a cell: its cheapest node so far and that node's cost
// from init, kept here so that a successor is compared without reading the node.
// A closed cell's cost is kClosed: no node replaces it.
struct CellBest {
  static constexpr double kClosed = -std::numeric_limits<double>::infinity();
  NodeId id = -1;
  double g = 0.0;
  bool in_use() const { return id >= 0; }
};

struct Lattice {
  double cell_m;
  int heading_bins;
  bool fine;
  Cell cell_of(const core::Pose& p, const core::Bounds& b) const {
    const double turns = (core::normalize_angle(p.heading) + std::numbers::pi) / (2.0 * std::numbers::pi);
    const auto heading = static_cast<std::int32_t>(std::floor(turns * heading_bins)) % heading_bins;
    return {index((p.x - b.x_min) / cell_m), index((p.y - b.y_min) / cell_m), 2 * heading + (fine ? 1 : 0)};
  }
  // Poses off the bounds by more than a few primitives are never asked of; the
  // clamp only keeps the cast defined.
  static std::int32_t index(double cells) {
    constexpr double kFar = 1 << 30;
    return static_cast<std::int32_t>(std::floor(std::clamp(cells, -kFar, kFar)));
  }
};

struct Node {
  core::Pose pose;
  double g = 0.0;      // cost from init, penalties included (m)
  double h = 0.0;      // the heuristic: cost still to go, at least (m)
  bool h_whole = true; // false: h is the grid's bound alone, the car's not yet added (HybridAstar::top)
  RsSegment motion;    // the primitive from the parent; length 0 at init
  Cell cell;
  NodeId parent = -1;
};

// A primitive from a node, with the pose it reaches and that pose's cell.
struct Successor {
  RsSegment motion;
  core::Pose pose;
  Cell cell;
};

int direction_of(const RsSegment& m) { return m.length_m > 0.0 ? 1 : m.length_m < 0.0 ? -1 : 0; }

RsPath single_segment(const RsSegment& m) {
  RsPath path;
  path.segments[0] = m;
  path.segment_count = 1;
  path.length_m = std::abs(m.length_m);
  return path;
}

class HybridAstar {
 public:
  // s is the search's own scenario: init and goal swapped when searching from
  // the goal. The clock runs from `start`, so the heuristic's grid is timed too.
  // motion is the scenario's checker (it does not depend on init and goal), built
  // once by the caller, which asks it which end is tighter.
  HybridAstar(const core::Scenario& s, const PlannerOptions& o, const Budget& budget, bool backwards,
              Clock::time_point start, const SearchLimits& limits, MotionChecker& motion)
      : start_(start), scenario_(s), opt_(o), budget_(budget), backwards_(backwards), cost_bound_m_(limits.cost_bound_m),
        gears_(o.hybrid.forward_only ? SearchGears::forward_only : limits.gears), ha_(o.hybrid), motion_(motion),
        grid_(s, o.hybrid.heuristic_cell_m), rho_(s.car.min_turning_radius),
        coarse_{o.hybrid.cell_size_m, o.hybrid.heading_bins, false},
        fine_{o.hybrid.cell_size_m / o.hybrid.contact_refinement, o.hybrid.heading_bins * o.hybrid.contact_refinement,
              o.hybrid.contact_refinement > 1},
        primitive_m_(primitive_length(coarse_)), fine_primitive_m_(primitive_length(fine_)),
        shortest_part_m_(1.01 * std::sqrt(2.0) * fine_.cell_m), keys_bound_cost_(o.hybrid.heuristic_weight == 1.0) {}

  PlanResult run();

 private:
  struct Open {
    double f;
    NodeId id;  // ids are given in the order of the pushes: ties go to the earlier push, deterministic
    bool operator>(const Open& o) const { return f != o.f ? f > o.f : id > o.id; }
  };

  // The car's shortest way with no obstacles, a lower bound of the cost still to go.
  double car_bound(const core::Pose& p) {
    constexpr double kNoBound = std::numeric_limits<double>::infinity();
    // In one gear, Dubins' length bounds the way from below far better where the
    // goal is behind (Reeds-Shepp's would change gear); a way in reverse driven
    // backwards is a forward way from the goal.
    return gears_ == SearchGears::forward_only   ? dubins_length(p, scenario_.goal, rho_)
           : gears_ == SearchGears::reverse_only ? dubins_length(scenario_.goal, p, rho_)
                                                 : motion_.distance_below(p, scenario_.goal, kNoBound);
  }
  double heuristic(const core::Pose& p) { return std::max(car_bound(p), grid_.distance_m(p.x, p.y)); }
  double step_cost(const Node& from, const RsSegment& m) const {
    double c = std::abs(m.length_m);
    // Searching backwards, a primitive the search drives forwards is driven in reverse.
    if ((m.length_m < 0.0) != backwards_) c *= ha_.reverse_penalty;
    if (m.kind != RsSegment::Kind::straight) c *= ha_.turn_penalty;
    const int before = direction_of(from.motion);
    if (before != 0 && before != direction_of(m)) c += ha_.gear_change_penalty_m;
    if (before != 0 && from.motion.kind != m.kind) c += ha_.steer_change_penalty_m;
    return c;
  }
  // Long enough to leave its cell, and at full lock to turn one heading cell.
  double primitive_length(const Lattice& l) const {
    return std::max(1.01 * std::sqrt(2.0) * l.cell_m, rho_ * 2.0 * std::numbers::pi / l.heading_bins);
  }
  Successor successor(const PoseTrig& at, const RsSegment& m, const Lattice& lattice) const {
    Successor s{m, advance(at, m.kind, m.length_m, rho_), {}};
    s.pose.heading = core::normalize_angle(s.pose.heading);
    s.cell = lattice.cell_of(s.pose, scenario_.bounds);
    return s;
  }
  void push(const Node& n) {
    const auto id = static_cast<NodeId>(nodes_.size());
    nodes_.push_back(n);
    best_in_cell_.assign(n.cell, {id, n.g});
    open_.push({key_of(n), id});
  }
  // The open list's least entry, its key whole; nullptr when the list is empty.
  // A successor is pushed keyed by the grid's bound alone (a look-up), and the
  // car's bound (a Reeds-Shepp or Dubins solve) is added when its entry first
  // reaches the top: a key only grows, so the least whole key is the one a search
  // with whole keys would have at its top (the same search, to the bit), and a
  // node that never reaches the top is never solved for. An entry superseded in
  // its cell is dropped unsolved, as run() would drop it, unless its key may end
  // the search (plain A* under a cost bound).
  const Open* top() {
    const bool superseded_keys_matter = keys_bound_cost_ && std::isfinite(cost_bound_m_);
    while (!open_.empty()) {
      const Open least = open_.top();
      Node& n = nodes_[static_cast<std::size_t>(least.id)];
      if (n.h_whole) return &open_.top();
      if (!superseded_keys_matter && superseded(least)) {
        open_.pop();
        continue;
      }
      n.h = std::max(car_bound(n.pose), n.h);
      n.h_whole = true;
      const double f = key_of(n);
      if (f == least.f) return &open_.top();
      open_.pop();
      open_.push({f, least.id});
    }
    return nullptr;
  }
  // A cheaper node has reached its cell since, or the cell is closed.
  bool superseded(const Open& o) const {
    const CellBest& best = *best_in_cell_.find(nodes_[static_cast<std::size_t>(o.id)].cell);
    return best.id != o.id || best.g == CellBest::kClosed;
  }
  double key_of(const Node& n) const { return n.g + ha_.heuristic_weight * n.h; }
  // Every path through the node costs more than the bound (g + h, h a lower bound).
  bool beyond_bound(const Open& o) const {
    const Node& n = nodes_[static_cast<std::size_t>(o.id)];
    return n.g + n.h > cost_bound_m_;
  }
  void expand(NodeId id);
  // The primitive from node id, whose pose (with its heading's cos and sin) is `at`.
  // known_free: its poses are known to be free (a free part), so it is not checked.
  bool add_successor(const PoseTrig& at, NodeId id, const Successor& next, bool known_free = false);
  // Blocked full primitives (of six) from which all six are tried short
  // (chosen on the shipped scenarios and TPCAP cases: docs/planner.md).
  static constexpr int kCrowded = 4;
  std::optional<double> free_part(const PoseTrig& from, const RsSegment& m, const MotionChecker::Contact& contact);
  std::optional<Piece> shot_to_goal(const core::Pose& from);
  PiecewisePath path_to(NodeId id) const;
  bool budget_left(std::int64_t expansions) const {
    if (!budget_.count_left(expansions)) return false;
    if (budget_.clock_left()) return true;
    stopped_by_clock_ = true;
    return false;
  }
  mutable bool stopped_by_clock_ = false;  // budget_left's answer came from the wall clock
  double elapsed_s() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  Clock::time_point start_;
  const core::Scenario& scenario_;
  const PlannerOptions& opt_;
  const Budget budget_;
  bool backwards_;
  double cost_bound_m_;
  SearchGears gears_;
  const HybridAstarOptions& ha_;
  MotionChecker& motion_;
  ObstacleDistanceGrid grid_;
  double rho_;
  Lattice coarse_, fine_;
  double primitive_m_, fine_primitive_m_, shortest_part_m_;
  // Plain A* (weight 1): a key, g + h, bounds the cost of every path through its node,
  // so the least key bounds every path left. Weighted, it says that of no path.
  bool keys_bound_cost_;
  ChunkedVector<Node, 15> nodes_;  // never moved as it grows; 2.6 MB chunks, in huge pages
  CellMap<Cell, CellHash, CellBest> best_in_cell_;
  std::priority_queue<Open, std::vector<Open>, std::greater<>> open_;
};

// The six full primitives on the coarse lattice. Each blocked one is also
// tried short, and as far as it is free, on the fine lattice; where most are
// blocked, all six are tried short. Not in Dolgov et al. or Nav2: a tight slot
// is left, or entered, only in moves shorter than its slack, and a move that
// uses the whole slack turns the car the most; without both TPCAP Case7's slot
// (1.07 car lengths) cannot be left at all (docs/planner.md, "Hybrid A*").
void HybridAstar::expand(NodeId id) {
  constexpr RsSegment::Kind kKinds[] = {RsSegment::Kind::left, RsSegment::Kind::straight, RsSegment::Kind::right};
  constexpr double kDirections[] = {1.0, -1.0};
  const PoseTrig at(nodes_[static_cast<std::size_t>(id)].pose);  // cos and sin once, for all six
  // One gear: kDirections[0] or [1] alone (a search in one gear never runs backwards).
  const int first = gears_ == SearchGears::reverse_only ? 1 : 0;
  const int end = gears_ == SearchGears::forward_only ? 1 : 2;
  // The six cells first, their slots of the cell map loaded together: each is
  // most often a cache miss, and six at once cost about one.
  Successor full[2][3];
  for (int d = first; d < end; ++d)
    for (int k = 0; k < 3; ++k) {
      full[d][k] = successor(at, {kKinds[k], kDirections[d] * primitive_m_}, coarse_);
      best_in_cell_.prefetch(full[d][k].cell);
    }
  bool tried_short[2][3] = {};
  int blocked = 0;
  for (int d = first; d < end; ++d)
    for (int k = 0; k < 3; ++k) {
      if (add_successor(at, id, full[d][k])) continue;
      ++blocked;
      add_successor(at, id, successor(at, {kKinds[k], kDirections[d] * fine_primitive_m_}, fine_));
      tried_short[d][k] = true;
    }
  if (blocked < kCrowded) return;
  for (int d = first; d < end; ++d)
    for (int k = 0; k < 3; ++k)
      if (!tried_short[d][k])
        add_successor(at, id, successor(at, {kKinds[k], kDirections[d] * fine_primitive_m_}, fine_));
}

// Adds the node the primitive reaches; false when the primitive collides (its
// free part, if any, is then added on the fine lattice). Nodes whose cell was
// reached as cheaply, or with no way to the goal, are left out before any check.
bool HybridAstar::add_successor(const PoseTrig& at, NodeId id, const Successor& next, bool known_free) {
  const RsSegment& m = next.motion;
  const Node& from = nodes_[static_cast<std::size_t>(id)];
  const double g = from.g + step_cost(from, m);
  // A closed cell's g is -infinity: nothing is added to it.
  if (const CellBest* known = best_in_cell_.find(next.cell); known && known->g <= g) return true;
  // The heuristic's two bounds: the grid's, a look-up, before the check, and the
  // car's, a Reeds-Shepp or Dubins length, when the node reaches the open list's top.
  const double around_m = grid_.distance_m(next.pose.x, next.pose.y);
  if (!std::isfinite(around_m)) return true;  // the grid has no way from there
  if (!known_free) {
    if (const auto contact = motion_.first_contact(at, single_segment(m))) {
      if (const auto part = free_part(at, m, *contact))
        add_successor(at, id, successor(at, {m.kind, std::copysign(*part, m.length_m)}, fine_), true);
      return false;
    }
  }
  push({next.pose, g, around_m, false, m, next.cell, id});
  return true;
}

// The longest free part of a blocked primitive, if at least a fine cell's diagonal
// (so that it leaves its cell): the poses between the check's last free pose and its
// first blocked one are checked at an eighth of their spacing, and the part ends at
// the last free one before a blocked one. Every pose up to there is then free at no
// more than the check's spacing, which is all that the swept check asks of a motion
// (motion.hpp), so the part is not checked again. (Was: six halvings of the
// primitive's length, each checked from the start: docs/planner.md, "Scaling".)
std::optional<double> HybridAstar::free_part(const PoseTrig& from, const RsSegment& m,
                                             const MotionChecker::Contact& contact) {
  constexpr int kSplits = 8;
  const double spacing_m = (contact.first_blocked_m - contact.last_free_m) / kSplits;
  const auto split_m = [&](int i) { return contact.last_free_m + i * spacing_m; };
  const auto split_free = [&](int i) {
    const PoseTrig at = advance_trig(from, m.kind, std::copysign(split_m(i), m.length_m), rho_);
    return motion_.pose_free(at.pose, at.cos_heading, at.sin_heading);
  };
  // A part shorter than shortest_part_m_ is no use, so the first split long enough
  // is asked first: when it is blocked (most often: the piece was blocked at its
  // first step), there is no part, whatever the splits before it say.
  int enough = 0;  // split 0 is the last free pose
  while (enough < kSplits && split_m(enough) < shortest_part_m_) ++enough;
  if (enough == kSplits || (enough > 0 && !split_free(enough))) return std::nullopt;
  int free = 0;
  for (int i = 1; i < kSplits; ++i) {
    if (i != enough && !split_free(i)) break;
    free = i;
  }
  if (free < enough) return std::nullopt;
  return split_m(free);
}

std::optional<Piece> HybridAstar::shot_to_goal(const core::Pose& from) {
  // Forward only: the cheapest word when a metre in reverse costs a kilometre,
  // which is an all-forward one (LSL and RSR always exist) unless none is free.
  // Reverse only: that word from the goal to here, driven backwards.
  constexpr ManoeuvreCost kForwardOnly{0.0, 1000.0};
  RsPath rs;
  switch (gears_) {
    case SearchGears::both: rs = motion_.solve(from, scenario_.goal); break;
    case SearchGears::forward_only: rs = motion_.solve_cheapest(from, scenario_.goal, kForwardOnly); break;
    case SearchGears::reverse_only: {
      const RsPath out = motion_.solve_cheapest(scenario_.goal, from, kForwardOnly);
      rs = reversed({{scenario_.goal, out}}, motion_.rs()).front().rs;
      break;
    }
  }
  if (gears_ != SearchGears::both) {
    const bool in_reverse = gears_ == SearchGears::reverse_only;
    for (int i = 0; i < rs.segment_count; ++i)
      if ((rs.segments[static_cast<std::size_t>(i)].length_m < 0.0) != in_reverse) return std::nullopt;
  }
  if (!motion_.piece_free(from, rs)) return std::nullopt;
  return Piece{from, rs};
}

// The primitives from init, consecutive ones of the same kind and direction
// joined into one segment, each piece starting where the last one ends.
PiecewisePath HybridAstar::path_to(NodeId id) const {
  std::vector<RsSegment> motions;
  for (NodeId n = id; nodes_[static_cast<std::size_t>(n)].parent >= 0; n = nodes_[static_cast<std::size_t>(n)].parent)
    motions.push_back(nodes_[static_cast<std::size_t>(n)].motion);
  PiecewisePath path;
  core::Pose at = scenario_.init;
  for (auto it = motions.rbegin(); it != motions.rend();) {
    RsSegment joined = *it;
    for (++it; it != motions.rend() && it->kind == joined.kind && direction_of(*it) == direction_of(joined); ++it)
      joined.length_m += it->length_m;
    path.push_back({at, single_segment(joined)});
    at = advance(at, joined.kind, joined.length_m, rho_);
    at.heading = core::normalize_angle(at.heading);
  }
  return path;
}

PlanResult HybridAstar::run() {
  push(Node{scenario_.init, 0.0, heuristic(scenario_.init), true, {}, coarse_.cell_of(scenario_.init, scenario_.bounds),
            -1});
  PlanResult result;
  std::int64_t expansions = 0, until_shot = 0;
  std::optional<PiecewisePath> found;
  while (!found) {
    const Open* least = this->top();
    if (!least || !budget_left(expansions)) break;
    const Open top = *least;
    if (beyond_bound(top)) {
      if (keys_bound_cost_) break;  // every path left is dearer than the bound
      open_.pop();  // weighted, a key says less of the bound: this node only
      continue;
    }
    open_.pop();
    if (superseded(top)) continue;
    const Node& n = nodes_[static_cast<std::size_t>(top.id)];
    best_in_cell_.find(n.cell)->g = CellBest::kClosed;
    ++expansions;
    if (--until_shot <= 0) {
      const core::Pose pose = n.pose;
      until_shot = std::max<std::int64_t>(1, static_cast<std::int64_t>(n.h / (ha_.analytic_ratio * ha_.cell_size_m)));
      if (const auto shot = shot_to_goal(pose)) {
        found = path_to(top.id);
        found->push_back({found->empty() ? pose : end_pose(*found, motion_.rs()), shot->rs});
        break;
      }
    }
    expand(top.id);
  }
  result.stats.iterations = expansions;
  if (found) {
    result.stats.time_to_first_path_s = elapsed_s();
    if (backwards_) {
      found = reversed(*found, motion_.rs());
      found->front().start = scenario_.goal;  // the real init, exactly
    }
    finish_found(result, *found, opt_, motion_);
  } else if (const Open* least = top(); !least || (keys_bound_cost_ && beyond_bound(*least))) {
    // (Weighted, a node beyond the bound says nothing of those after it: only an
    // empty open list is no path.)
    result.status = PlanStatus::no_path;
  }
  result.stats.tree_size = static_cast<std::int64_t>(nodes_.size());
  if (opt_.record_tree) {
    for (std::size_t i = 0; i < nodes_.size(); ++i)
      if (const Node& n = nodes_[i]; n.parent >= 0)
        result.tree_edges.push_back(
            edge_polyline(motion_.rs(), nodes_[static_cast<std::size_t>(n.parent)].pose, single_segment(n.motion)));
  }
  record_counters(result, motion_, elapsed_s());
  result.stats.stopped_by_clock = stopped_by_clock_;
  return result;
}

}  // namespace

PlanResult plan_hybrid_astar(const core::Scenario& scenario, const PlannerOptions& options, const Budget& budget) {
  return plan_hybrid_astar_within(scenario, options, budget, SearchLimits{});
}

PlanResult plan_hybrid_astar_within(const core::Scenario& scenario, const PlannerOptions& options,
                                    const Budget& budget, const SearchLimits& limits) {
  const auto start = Clock::now();
  const bool one_gear = options.hybrid.forward_only || limits.gears != SearchGears::both;
  MotionChecker motion(scenario, options.sweep_step_m, options.rs);
  const bool from_goal = options.hybrid.from_tighter_end && !one_gear &&
                         motion.clearance(scenario.goal) < motion.clearance(scenario.init);
  if (one_gear && options.opt != Optimization::none) {
    // The optimisations shorten with Reeds-Shepp paths, which change gear: none here.
    PlannerOptions forward = options;
    forward.opt = Optimization::none;
    return HybridAstar(scenario, forward, budget, false, start, limits, motion).run();
  }
  if (!from_goal) return HybridAstar(scenario, options, budget, false, start, limits, motion).run();
  core::Scenario swapped = scenario;
  std::swap(swapped.init, swapped.goal);
  return HybridAstar(swapped, options, budget, true, start, limits, motion).run();
}

}  // namespace parkstack::planner::detail
