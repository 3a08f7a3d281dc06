// The Accelerated RRT* of the paper (Algorithm 1), with the nearest-neighbour
// variants of Section 5 and the path optimisations of Section 4.2.
#include "arrt.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "chunked_vector.hpp"
#include "finish.hpp"
#include "occupied_cells.hpp"
#include "parkstack/core/random.hpp"
#include "parkstack/planner/motion.hpp"
#include "parkstack/planner/optimize.hpp"
#include "parkstack/planner/y_index.hpp"

namespace parkstack::planner::detail {

namespace {

using Clock = std::chrono::steady_clock;
using NodeId = std::int32_t;
constexpr double kMinGain = 1e-9;  // m: the least cost gain a rewiring must bring
constexpr double kBoundRounding = 1e-12;  // relative: far above a lower bound's rounding, far below any real gap
// Anytime and quality mode optimise this many of the cheapest paths found, and the first.
constexpr std::size_t kOptimisedCandidates = 4;
constexpr double kGoalSampleHeadingSigmaRad = 0.3;  // spread of the goal-biased samples' headings

struct Node {
  core::Pose pose;
  NodeId parent = -1;
  double cost = 0.0;  // ccost: the cost from the root
  RsPath edge;        // the path driven from the parent
  std::vector<NodeId> children;
};

class AcceleratedRrtStar {
 public:
  AcceleratedRrtStar(const core::Scenario& s, const PlannerOptions& o, const Budget& budget)
      : scenario_(s),
        opt_(o),
        budget_(budget),
        motion_(s, o.sweep_step_m, o.rs),
        rng_(o.seed),
        index_(s.bounds.y_min, s.bounds.y_max, o.arrt.iy_step_m),
        node_cells_(s.bounds, o.goal_dist_m),
        gamma_(near_radius_gamma(s)) {}

  PlanResult run();

  // A step at a time, for the bidirectional search (BidirectionalSearch below).
  void begin(Clock::time_point start);
  /// One iteration of Algorithm 1 (sample, extend, expand the new nodes to the
  /// goal); true when a node reached the goal. The nodes it added are those
  /// from size() before the call on.
  bool step();
  std::size_t size() const { return tree_.size(); }
  const core::Pose& pose_of(NodeId id) const { return node(id).pose; }
  NodeId nearest_by_position(const core::Pose& p) const { return index_.nearest(p.position()); }
  MotionChecker& motion() { return motion_; }
  /// The pieces from init to node n.
  PiecewisePath path_to(NodeId n) const;
  /// The goal node of the cheapest path found; -1 when none.
  NodeId best_goal_node() const;
  bool found_goal() const { return !goal_nodes_.empty(); }
  /// Every edge of the tree as drawn (record_tree).
  void append_edges(std::vector<std::vector<core::Pose>>& out) const {
    for (std::size_t i = 1; i < tree_.size(); ++i)
      out.push_back(edge_polyline(motion_.rs(), node(tree_[i].parent).pose, tree_[i].edge));
  }
  /// The goal nodes of the n cheapest paths found (length, plus the cusp penalty per cusp), cheapest first.
  std::vector<NodeId> cheapest_goal_nodes(std::size_t n) const;
  bool budget_left(std::int64_t iteration) const {
    if (!budget_.count_left(iteration)) return false;
    // Quality mode: refine for so many iterations after the one that found the first path.
    if (opt_.refine_iterations > 0 && first_path_iteration_ >= 0 &&
        iteration >= first_path_iteration_ + opt_.refine_iterations)
      return false;
    if (budget_.clock_left()) return true;
    stopped_by_clock_ = true;
    return false;
  }
  double elapsed_s() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  /// Whether budget_left ever said no because the wall clock, not a count, ran out.
  bool stopped_by_clock() const { return stopped_by_clock_; }

 private:
  bool extend(const core::Pose& sample, std::vector<NodeId>& new_nodes);
  bool expand_to_goal(NodeId from);
  PlanResult make_result(std::int64_t iterations);
  static double near_radius_gamma(const core::Scenario& s);
  /// at: the node's pose with its heading's cos and sin (kept for NearNodes' bounds).
  NodeId add_node(const PoseTrig& at, NodeId parent, const RsPath& edge);
  core::Pose random_sample();
  NodeId nearest_neighbor(const core::Pose& q);
  // Into out (cleared): a buffer each caller keeps, so that a steer allocates nothing.
  void steer_stops(const RsPath& path, std::vector<double>& out) const;
  double near_radius() const;
  /// NearNodes of ns (with its heading's cos and sin) into near_, with each one's RS
  /// lower bound to ns in near_bound_ (Connect and Rewire ask for the same bound, which
  /// is symmetric).
  void near_nodes(const PoseTrig& ns);
  /// ns_trig: ns with its heading's cos and sin; blocked_at_m: where along from_pn a
  /// pose was found in collision (asked first), or < 0.
  NodeId connect(const PoseTrig& ns_trig, NodeId pn, const RsPath& from_pn, double blocked_at_m);
  void rewire(NodeId ns);
  void reparent(NodeId child, NodeId parent, const RsPath& edge);
  bool is_near(const core::Pose& a, const core::Pose& b) const {
    return core::distance(a, b) < opt_.goal_dist_m &&
           core::heading_difference(a.heading, b.heading) < opt_.goal_angle_rad;
  }
  /// Records a node near the goal; true when the search should stop there.
  bool goal_found(NodeId n);
  Node& node(NodeId id) { return tree_[static_cast<std::size_t>(id)]; }
  const Node& node(NodeId id) const { return tree_[static_cast<std::size_t>(id)]; }
  /// Node id's pose with its heading's cos and sin, as PoseTrig works them out (a
  /// reference into a vector that add_node grows: not to be kept across an add).
  const PoseTrig& trig_of(NodeId id) const { return trig_[static_cast<std::size_t>(id)]; }
  /// A node near p (IsNear), other than `except`; -1 when there is none.
  NodeId same_node(const core::Pose& p, NodeId except = -1) const;

  const core::Scenario& scenario_;
  const PlannerOptions& opt_;
  const Budget budget_;
  MotionChecker motion_;
  core::Rng rng_;
  YBucketIndex index_;
  OccupiedCells node_cells_;  // same_node's quick "none near": the y-index answers only where some node may be
  double gamma_;
  ChunkedVector<Node> tree_;  // never moved as it grows
  std::vector<NodeId> goal_nodes_;
  Clock::time_point start_;
  double first_path_s_ = -1.0;
  std::int64_t first_path_iteration_ = -1;  // the iteration that found it
  mutable bool stopped_by_clock_ = false;    // budget_left's answer came from the wall clock
  std::int64_t iteration_ = 0;              // steps taken
  PiecewisePath first_path_;                // when refining: the first path as it was found
  std::vector<NodeId> near_, scratch_, new_nodes_;  // reused buffers
  std::vector<double> near_bound_;
  std::vector<std::pair<double, NodeId>> connect_order_;  // connect's candidates, cheapest bound first
  std::vector<double> steer_stops_, goal_stops_;  // steer_stops' of extend and of expand_to_goal
  std::vector<PoseTrig> trig_;  // per node, beside tree_: the lower bounds of NearNodes read only these
  mutable std::size_t near_radius_size_ = 0;  // the tree size near_radius_m_ is for (never 0: the root)
  mutable double near_radius_m_ = 0.0;
};

NodeId AcceleratedRrtStar::add_node(const PoseTrig& at, NodeId parent, const RsPath& edge) {
  const core::Pose& pose = at.pose;
  const NodeId id = static_cast<NodeId>(tree_.size());
  Node n{pose, parent, parent >= 0 ? node(parent).cost + edge.length_m : 0.0, edge, {}};
  tree_.push_back(std::move(n));
  trig_.push_back(at);
  if (parent >= 0) node(parent).children.push_back(id);
  index_.add(id, pose.position(), pose.heading);  // AddIY (Algorithm 2)
  node_cells_.add(pose.position());
  return id;
}

core::Pose AcceleratedRrtStar::random_sample() {
  if (opt_.arrt.goal_bias > 0.0 && rng_.uniform01() < opt_.arrt.goal_bias) {
    // Near the goal: a tight slot is entered only from poses close to its own,
    // which uniform samples almost never hit (departure from the paper).
    const core::Pose& g = scenario_.goal;
    const double sigma_m = 0.5 * scenario_.car.length;
    return {g.x + sigma_m * rng_.normal(), g.y + sigma_m * rng_.normal(),
            core::normalize_angle(g.heading + kGoalSampleHeadingSigmaRad * rng_.normal())};
  }
  // RandomSample: uniform over the whole search space, obstacles included (Section 3.2).
  const auto& b = scenario_.bounds;
  const double x = rng_.uniform(b.x_min, b.x_max);
  const double y = rng_.uniform(b.y_min, b.y_max);
  return {x, y, rng_.uniform(-std::numbers::pi, std::numbers::pi)};
}

NodeId AcceleratedRrtStar::nearest_neighbor(const core::Pose& q) {
  if (opt_.arrt.nn == NearestNeighbor::euclidean) return index_.nearest(q.position());  // Algorithm 2
  // Reeds-Shepp cost (Section 5): over the whole tree. By default a node whose
  // lower bound already exceeds the best cost cannot win and is not solved (the
  // same nearest node, found faster); nn_brute_force solves every node, as the paper ran it.
  // Where the bound is tight (a straight line, a pure turn) it can round a few
  // ulps above the node's own distance: only a bound above the best by more than
  // kBoundRounding (relative) prunes, so that a tie goes as brute force takes it.
  const bool same_heading = opt_.arrt.nn == NearestNeighbor::reeds_shepp_same_heading;
  const bool prune = !opt_.arrt.nn_brute_force;
  NodeId best = -1;
  double best_cost = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < tree_.size(); ++i) {
    core::Pose from = tree_[i].pose;
    if (same_heading) from.heading = q.heading;  // headings temporarily set to the same value
    if (prune && motion_.rs().lower_bound(from, q) > best_cost * (1.0 + kBoundRounding)) continue;
    const double c = motion_.distance_below(from, q, best_cost);
    if (c < best_cost) {
      best_cost = c;
      best = static_cast<NodeId>(i);
    }
  }
  return best;
}

void AcceleratedRrtStar::steer_stops(const RsPath& path, std::vector<double>& out) const {
  // Steer: the arc lengths of the new nodes along the RS path: every
  // node_spacing, at every cusp, and the end (the poses come lazily, from a
  // PathWalk, since the goal expansion usually stops at its first collision).
  // The three sorted runs are merged (was: gathered and sorted), and a stop within
  // 1e-6 m of the last one kept is left out.
  const CuspArcLengths cusps = cusp_arc_lengths(path);
  out.clear();
  double last = 0.0;
  const auto keep = [&](double s) {
    if (s - last < 1e-6) return;
    out.push_back(s);
    last = s;
  };
  const double* cusp = cusps.begin();
  const auto keep_cusps_up_to = [&](double s) {
    for (; cusp != cusps.end() && *cusp <= s; ++cusp) keep(*cusp);
  };
  for (double s = opt_.arrt.node_spacing_m; s < path.length_m; s += opt_.arrt.node_spacing_m) {
    keep_cusps_up_to(s);
    keep(s);
  }
  keep_cusps_up_to(path.length_m);
  keep(path.length_m);
  keep_cusps_up_to(std::numeric_limits<double>::infinity());
}

double AcceleratedRrtStar::near_radius_gamma(const core::Scenario& s) {
  // Karaman & Frazzoli (2011): r = gamma (log n / n)^(1/d) with d = 3 and
  // gamma > 2 (1 + 1/d)^(1/d) (mu(X) / zeta_d)^(1/d). The RS cost is in metres,
  // so heading is measured as arc at the turning radius: mu = area * 2 pi rho.
  const double mu = s.bounds.width() * s.bounds.height() * 2.0 * std::numbers::pi * s.car.min_turning_radius;
  const double zeta = 4.0 / 3.0 * std::numbers::pi;
  return 2.0 * std::cbrt(1.0 + 1.0 / 3.0) * std::cbrt(mu / zeta);
}

double AcceleratedRrtStar::near_radius() const {
  // NearNodes, Connect and Rewire ask at the same tree size: its log and cbrt once.
  if (near_radius_size_ != tree_.size()) {
    near_radius_size_ = tree_.size();
    const double n = static_cast<double>(tree_.size()) + 1.0;
    near_radius_m_ = std::min(gamma_ * std::cbrt(std::log(n) / n), opt_.arrt.near_radius_max_m);
  }
  return near_radius_m_;
}

void AcceleratedRrtStar::near_nodes(const PoseTrig& ns) {
  // NearNodes: Cost(n, ns) < r. The Euclidean ball is a superset; the cheap
  // lower bound thins it; the RS cost itself is solved lazily in Connect/Rewire.
  const core::Pose& pose = ns.pose;
  const double r = near_radius();
  scratch_.clear();
  // Two of the lower bound's own terms (ReedsShepp's turn_term_m and sideways_m): the
  // heading's turn at 1/rho per metre, and a node's offset from the new pose's line of
  // heading (from offset_reaching(r) on, the sideways term reaches r). A node for which
  // either alone reaches r (as most of the ball's do) is left out by the index, which
  // keeps each node's position and heading, before its bound: its acos and the look-up
  // of the node's cos and sin are never needed.
  const ReedsShepp& rs = motion_.rs();
  const double offset_out_m = rs.offset_reaching(r);
  index_.within(
      pose.position(), r,
      [&](const Eigen::Vector2d& at, double heading) {
        return rs.turn_term_m(heading, pose.heading) < r &&
               ReedsShepp::sideways_m(ns, pose.x - at.x(), pose.y - at.y()) < offset_out_m;
      },
      scratch_);
  near_.clear();
  near_bound_.clear();
  for (NodeId id : scratch_) {
    const double bound = rs.lower_bound(trig_of(id), ns);
    if (bound >= r) continue;
    near_.push_back(id);
    near_bound_.push_back(bound);
  }
}

NodeId AcceleratedRrtStar::connect(const PoseTrig& ns_trig, NodeId pn, const RsPath& from_pn, double blocked_at_m) {
  const core::Pose& ns = ns_trig.pose;
  // Connect: the candidate minimising the cost of ns whose path to ns is free.
  const double r = near_radius();
  NodeId best = -1;
  double best_cost = std::numeric_limits<double>::infinity();
  RsPath best_edge;
  const auto pn_free = [&] {
    const PoseTrig& from = trig_of(pn);
    return blocked_at_m >= 0.0 ? motion_.piece_free_asking_first(from, from_pn, blocked_at_m)
                               : motion_.piece_free(from, from_pn);
  };
  if (pn >= 0 && pn_free()) {
    best = pn;
    best_cost = node(pn).cost + from_pn.length_m;
    best_edge = from_pn;
  }
  // Cheapest lower bound first, so the search can stop as soon as no candidate can win.
  std::vector<std::pair<double, NodeId>>& order = connect_order_;
  order.clear();
  for (std::size_t i = 0; i < near_.size(); ++i) {
    if (near_[i] == pn) continue;
    order.push_back({node(near_[i]).cost + near_bound_[i], near_[i]});
  }
  std::sort(order.begin(), order.end());
  for (const auto& [bound, id] : order) {
    if (bound >= best_cost) break;
    const Node& n = node(id);
    const PoseTrig& from = trig_of(id);
    const RsPath edge = motion_.solve_below(from, ns, std::min(r, best_cost - n.cost));
    if (edge.length_m >= r || n.cost + edge.length_m >= best_cost) continue;
    if (!motion_.piece_free(from, edge)) continue;
    best = id;
    best_cost = n.cost + edge.length_m;
    best_edge = edge;
  }
  if (best < 0) return -1;
  return add_node(ns_trig, best, best_edge);
}

void AcceleratedRrtStar::reparent(NodeId child, NodeId parent, const RsPath& edge) {
  Node& c = node(child);
  auto& siblings = node(c.parent).children;
  const auto it = std::find(siblings.begin(), siblings.end(), child);
  assert(it != siblings.end());
  siblings.erase(it);
  c.parent = parent;
  c.edge = edge;
  node(parent).children.push_back(child);
  // Costs of the whole subtree change by the same amount.
  const double delta = node(parent).cost + edge.length_m - c.cost;
  std::vector<NodeId> stack{child};
  while (!stack.empty()) {
    Node& n = node(stack.back());
    stack.pop_back();
    n.cost += delta;
    stack.insert(stack.end(), n.children.begin(), n.children.end());
  }
}

void AcceleratedRrtStar::rewire(NodeId ns) {
  // Rewire: near nodes that become cheaper through ns take ns as their parent.
  const double r = near_radius();
  const Node& s = node(ns);
  const PoseTrig from = trig_of(ns);
  const double base = s.cost;
  const NodeId parent = s.parent;
  for (std::size_t i = 0; i < near_.size(); ++i) {
    const NodeId id = near_[i];
    if (id == parent || id == 0) continue;
    const Node& n = node(id);
    // A margin keeps rounding from ever making a node its own ancestor.
    if (base + near_bound_[i] >= n.cost - kMinGain) continue;
    const RsPath edge = motion_.solve_below(from, n.pose, std::min(r, n.cost - kMinGain - base));
    if (edge.length_m >= r || base + edge.length_m >= n.cost - kMinGain) continue;
    if (!motion_.piece_free(from, edge)) continue;
    reparent(id, ns, edge);
  }
}

NodeId AcceleratedRrtStar::same_node(const core::Pose& p, NodeId except) const {
  // IsNear also tells "two nodes are the same" (Section 3.2): a pose that is
  // near an existing node adds nothing but duplicate work.
  if (!node_cells_.maybe_within(p.position())) return -1;
  return index_.first_within(p.position(), opt_.goal_dist_m,
                             [&](NodeId id) { return id != except && is_near(node(id).pose, p); });
}

bool AcceleratedRrtStar::goal_found(NodeId n) {
  if (!is_near(node(n).pose, scenario_.goal)) return false;
  goal_nodes_.push_back(n);
  if (first_path_s_ < 0.0) {
    first_path_s_ = elapsed_s();
    first_path_iteration_ = iteration_;
    // As the paper's mode returns it: rewiring may later change this node's path.
    if (opt_.anytime || opt_.refine_iterations > 0) first_path_ = path_to(n);
  }
  return !opt_.anytime && opt_.refine_iterations == 0;  // GoalFound ends the search unless we keep improving
}

PiecewisePath AcceleratedRrtStar::path_to(NodeId last) const {
  PiecewisePath out;
  for (NodeId id = last; node(id).parent >= 0; id = node(id).parent) {
    const Node& n = node(id);
    out.push_back({node(n.parent).pose, n.edge});
  }
  std::reverse(out.begin(), out.end());
  return out;
}

bool AcceleratedRrtStar::extend(const core::Pose& sample, std::vector<NodeId>& new_nodes) {
  // Algorithm 1, lines 6-19: steer from the nearest node towards the sample,
  // connect and rewire every new node. True when a new node reached the goal.
  const NodeId nearest = nearest_neighbor(sample);                  // line 6
  const PoseTrig nearest_trig = trig_of(nearest);
  NodeId pn = nearest;                                              // line 7
  double pn_s = 0.0;
  bool pn_on_path = true;
  // The first stop since pn's found in collision, if any: the piece from pn passes
  // near it, and a blocked piece (nearly half of them) is found at once there.
  double blocked_s = -1.0;
  new_nodes.clear();                                                // line 8
  const RsPath steered = motion_.solve(nearest_trig, sample);
  PathWalk walk(nearest_trig, steered, motion_.rs().turning_radius());
  steer_stops(steered, steer_stops_);
  for (const double s : steer_stops_) {                             // line 9
    const PoseTrig at = walk.at_trig(s);
    const core::Pose& pose = at.pose;
    if (const NodeId same = same_node(pose); same >= 0) {
      pn = same;  // already in the tree: go on from there
      pn_on_path = false;
      blocked_s = -1.0;
      continue;
    }
    // A pose in collision cannot connect: skip the RS solves of Connect.
    if (!motion_.pose_free(pose, at.cos_heading, at.sin_heading)) {
      if (blocked_s < 0.0) blocked_s = s;
      continue;
    }
    near_nodes(at);                                                 // line 10 (pn joins in connect)
    // From a node on the steered path its stretch is exact; from a node found by
    // IsNear instead, the RS path from that node's own pose is needed.
    const RsPath from_pn = pn_on_path ? sub_path(steered, pn_s, s) : motion_.solve(trig_of(pn), pose);
    const NodeId added = connect(at, pn, from_pn, pn_on_path && blocked_s >= 0.0 ? blocked_s - pn_s : -1.0);  // line 11
    if (added < 0) continue;
    blocked_s = -1.0;
    rewire(added);                                                  // line 12
    new_nodes.push_back(added);                                     // line 13
    if (goal_found(added)) return true;                             // lines 14-16
    pn = added;                                                     // line 17
    pn_s = s;
    pn_on_path = true;
  }
  return false;
}

bool AcceleratedRrtStar::expand_to_goal(NodeId from) {
  // Algorithm 1, lines 21-30: follow the RS path from a new node to the goal
  // for as long as it is free. True when it reached the goal.
  const PoseTrig start = trig_of(from);                              // line 21
  const RsPath to_goal = motion_.solve(start, scenario_.goal);
  double from_s = 0.0;
  PathWalk walk(start, to_goal, motion_.rs().turning_radius());
  steer_stops(to_goal, goal_stops_);
  for (const double s : goal_stops_) {                              // line 22
    const PoseTrig at = walk.at_trig(s);
    const core::Pose& pose = at.pose;
    // A pose already in the tree was expanded towards the goal before, along this same RS path;
    // the node this expansion stands on (its start, or the node it just added) is not such a pose.
    if (same_node(pose, from) >= 0) return false;
    const RsPath edge = sub_path(to_goal, from_s, s);
    if (!motion_.piece_free_asking_first(trig_of(from), edge, edge.length_m)) return false;  // lines 23-25
    from = add_node(at, from, edge);                                // line 26
    if (goal_found(from)) return true;                              // lines 27-29
    from_s = s;                                                     // line 30
  }
  return false;
}

PlanResult AcceleratedRrtStar::make_result(std::int64_t iterations) {
  PlanResult result;
  result.stats.iterations = iterations;
  if (!goal_nodes_.empty()) {
    if (first_path_.empty()) {  // the paper's mode: the one path found
      finish_found(result, path_to(goal_nodes_.front()), opt_, motion_);  // line 33: OptPath
    } else {  // anytime or quality mode: the first path as found and the cheapest few now, each optimised
      std::vector<PiecewisePath> candidates{first_path_};
      for (NodeId g : cheapest_goal_nodes(kOptimisedCandidates)) candidates.push_back(path_to(g));
      finish_best_of(result, candidates, opt_, motion_);
    }
    result.stats.time_to_first_path_s = first_path_s_;
  }
  result.stats.tree_size = static_cast<std::int64_t>(tree_.size());
  if (opt_.record_tree) append_edges(result.tree_edges);
  record_counters(result, motion_, elapsed_s());
  result.stats.stopped_by_clock = stopped_by_clock_;
  return result;
}

void AcceleratedRrtStar::begin(Clock::time_point start) {
  start_ = start;
  add_node(PoseTrig(scenario_.init), -1, {});
}

bool AcceleratedRrtStar::step() {
  ++iteration_;
  const core::Pose sample = random_sample();                        // line 5
  bool reached = extend(sample, new_nodes_);
  // Lines 20-31: expand every new node towards the goal.
  for (std::size_t k = 0; k < new_nodes_.size() && !reached; ++k) reached = expand_to_goal(new_nodes_[k]);
  return reached;
}

NodeId AcceleratedRrtStar::best_goal_node() const {
  return goal_nodes_.empty() ? -1 : cheapest_goal_nodes(1).front();
}

std::vector<NodeId> AcceleratedRrtStar::cheapest_goal_nodes(std::size_t n) const {
  // With a manoeuvre cost, each goal node's cost counts its path's cusps and reverse
  // metres (a walk to the root each).
  const ManoeuvreCost manoeuvre = opt_.manoeuvre_cost();
  std::vector<std::pair<double, NodeId>> ranked;
  for (NodeId g : goal_nodes_)
    ranked.push_back({manoeuvre.is_length() ? node(g).cost : manoeuvre_cost(path_to(g), manoeuvre), g});
  const std::size_t keep = std::min(n, ranked.size());
  std::partial_sort(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(keep), ranked.end());
  std::vector<NodeId> out;
  for (std::size_t i = 0; i < keep; ++i) out.push_back(ranked[i].second);
  return out;
}

PlanResult AcceleratedRrtStar::run() {
  begin(Clock::now());
  bool reached = false;
  while (!reached && budget_left(iteration_)) reached = step();     // Algorithm 1, line 4
  return make_result(iteration_);
}

// Bidirectional search (not in the paper; its future work, after Jordan & Perez
// 2013, "Optimal Bidirectional Rapidly-Exploring Random Trees", and Klemm et
// al. 2015, "RRT*-Connect"): a second tree grown by the same algorithm from the
// goal towards the start, its paths driven backwards. Each new node of either
// tree tries one free RS path to the other tree's nearest node (Euclidean);
// the first that is free, or either tree reaching its own target, ends the search
// (anytime and quality mode: then the forward tree alone goes on improving).
class BidirectionalSearch {
 public:
  BidirectionalSearch(const core::Scenario& s, const PlannerOptions& o, const Budget& budget)
      : reversed_scenario_(swapped(s)), reversed_options_(seeded_apart(o)), opt_(o),
        forward_(s, o, budget), backward_(reversed_scenario_, reversed_options_, budget) {}

  PlanResult run() {
    const auto start = Clock::now();
    forward_.begin(start);
    backward_.begin(start);
    std::int64_t iteration = 0;
    std::optional<PiecewisePath> found;
    double found_at_s = 0.0;
    while (!found && forward_.budget_left(iteration)) {
      ++iteration;
      found = grow(forward_, backward_, true);
      if (!found) found = grow(backward_, forward_, false);
      if (found) found_at_s = forward_.elapsed_s();
    }
    PlanResult result;
    if (found && (opt_.anytime || opt_.refine_iterations > 0)) {
      // Anytime and quality mode: the forward tree goes on growing (its goal expansion
      // finds the paths); the path where the trees met stays a candidate.
      for (std::int64_t k = 0; (opt_.anytime || k < opt_.refine_iterations) && forward_.budget_left(iteration); ++k) {
        ++iteration;
        forward_.step();
      }
      std::vector<PiecewisePath> candidates{*found};
      for (NodeId g : forward_.cheapest_goal_nodes(kOptimisedCandidates)) candidates.push_back(forward_.path_to(g));
      finish_best_of(result, candidates, opt_, forward_.motion());
      result.stats.time_to_first_path_s = found_at_s;
    } else if (found) {
      finish_found(result, *found, opt_, forward_.motion());
      result.stats.time_to_first_path_s = found_at_s;
    }
    result.stats.iterations = iteration;
    result.stats.tree_size = static_cast<std::int64_t>(forward_.size() + backward_.size());
    if (opt_.record_tree) {
      forward_.append_edges(result.tree_edges);
      backward_.append_edges(result.tree_edges);  // drawn as grown, from the goal
    }
    result.stats.rs_solves = forward_.motion().rs_solves() + backward_.motion().rs_solves();
    result.stats.collision_checks = forward_.motion().collision_checks() + backward_.motion().collision_checks();
    result.stats.elapsed_s = forward_.elapsed_s();
    result.stats.stopped_by_clock = forward_.stopped_by_clock();
    return result;
  }

 private:
  static core::Scenario swapped(core::Scenario s) {
    std::swap(s.init, s.goal);
    return s;
  }
  static PlannerOptions seeded_apart(PlannerOptions o) {
    o.seed ^= 0x9e3779b97f4a7c15ULL;  // the backward tree draws its own samples
    o.anytime = false;                // and stops growing when the trees meet
    o.refine_iterations = 0;
    return o;
  }

  // One step of `tree`, then its new nodes try to meet `other`. `forward` says
  // which tree `tree` is (the path is assembled start to goal).
  std::optional<PiecewisePath> grow(AcceleratedRrtStar& tree, AcceleratedRrtStar& other, bool forward) {
    const std::size_t before = tree.size();
    // The forward tree reaching the goal is a path; the backward tree reaching
    // the start only comes near it, so that node joins by a bridge like any other.
    // (Refining, the forward tree's step does not stop at the goal: found_goal() tells.)
    tree.step();
    if (forward && tree.found_goal()) return tree.path_to(tree.best_goal_node());
    MotionChecker& motion = forward_.motion();
    for (std::size_t id = before; id < tree.size(); ++id) {
      const auto n = static_cast<NodeId>(id);
      const NodeId m = other.nearest_by_position(tree.pose_of(n));
      const NodeId f = forward ? n : m, b = forward ? m : n;
      const core::Pose& from = forward_.pose_of(f);
      const RsPath bridge = motion.solve(from, backward_.pose_of(b));
      if (!motion.piece_free(from, bridge)) continue;
      PiecewisePath path = forward_.path_to(f);
      path.push_back({from, bridge});
      for (const Piece& p : reversed(backward_.path_to(b), motion.rs())) path.push_back(p);
      return path;
    }
    return std::nullopt;
  }

  core::Scenario reversed_scenario_;
  PlannerOptions reversed_options_;
  const PlannerOptions& opt_;
  AcceleratedRrtStar forward_, backward_;
};

}  // namespace

PlanResult plan_arrt(const core::Scenario& scenario, const PlannerOptions& options, const Budget& budget) {
  if (options.arrt.goal_tree) return BidirectionalSearch(scenario, options, budget).run();
  AcceleratedRrtStar planner(scenario, options, budget);
  return planner.run();
}

}  // namespace parkstack::planner::detail
