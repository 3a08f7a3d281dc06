#include "parkstack/planner/optimize.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace parkstack::planner {

double cost(const PiecewisePath& path) {
  double c = 0.0;
  for (const auto& p : path) c += p.rs.length_m;
  return c;
}

core::Pose end_pose(const PiecewisePath& path, const ReedsShepp& rs) {
  return rs.pose_at(path.back().start, path.back().rs, path.back().rs.length_m);
}

PiecewisePath split_at_cusps(const PiecewisePath& path, const ReedsShepp& rs) {
  PiecewisePath out;
  for (const auto& piece : path) {
    double from = 0.0;
    const CuspArcLengths cusps = cusp_arc_lengths(piece.rs);
    std::vector<double> cuts(cusps.begin(), cusps.end());
    cuts.push_back(piece.rs.length_m);
    for (double to : cuts) {
      out.push_back({rs.pose_at(piece.start, piece.rs, from), sub_path(piece.rs, from, to)});
      from = to;
    }
  }
  return out;
}

core::Path to_path(const PiecewisePath& path, const ReedsShepp& rs, double step_m) {
  core::Path out;
  for (std::size_t i = 0; i < path.size(); ++i) rs.sample(path[i].start, path[i].rs, step_m, out.points, i > 0);
  // A direction change between pieces is a cusp too: give it both directions.
  for (std::size_t i = 1; i < out.points.size(); ++i) {
    auto& prev = out.points[i - 1];
    if (prev.direction != out.points[i].direction && prev.pose != out.points[i].pose) {
      core::PathPoint cusp = prev;  // the cusp pose, with the next stretch's direction and curvature
      cusp.direction = out.points[i].direction;
      cusp.curvature = out.points[i].curvature;
      out.points.insert(out.points.begin() + static_cast<std::ptrdiff_t>(i), cusp);
      ++i;
    }
  }
  return out;
}

namespace {

core::Direction first_direction(const Piece& p) {
  return p.rs.segment_count > 0 && p.rs.segments[0].length_m < 0.0 ? core::Direction::reverse
                                                                   : core::Direction::forward;
}

// The gears along an RS path, in order; a segment of no length has none.
template <class F>
void for_each_gear(const RsPath& rs, F&& f) {
  for (int k = 0; k < rs.segment_count; ++k)
    if (rs.segments[k].length_m != 0.0) f(rs.segments[k].length_m < 0.0 ? core::Direction::reverse : core::Direction::forward);
}

// A gear as a Dijkstra state's index: forward, reverse, or none yet (at init).
constexpr int kNoGear = 2;
int gear_index(core::Direction d) { return d == core::Direction::forward ? 0 : 1; }

// Cusps inside the RS path, the gear it starts in and the gear it ends in (kNoGear when it has no length).
struct Gears {
  int cusps = 0, first = kNoGear, last = kNoGear;
};
Gears gears_of(const RsPath& rs) {
  Gears g;
  for_each_gear(rs, [&](core::Direction d) {
    const int i = gear_index(d);
    if (g.first == kNoGear) g.first = i;
    else if (i != g.last) ++g.cusps;
    g.last = i;
  });
  return g;
}

}  // namespace

int cusps(const PiecewisePath& path) {
  int count = 0, last = kNoGear;
  for (const auto& piece : path) {
    const Gears g = gears_of(piece.rs);
    count += g.cusps + (last != kNoGear && g.first != kNoGear && g.first != last ? 1 : 0);
    if (g.last != kNoGear) last = g.last;
  }
  return count;
}

double reverse_length(const RsPath& rs) {
  double reverse_m = 0.0;
  for (int k = 0; k < rs.segment_count; ++k)
    if (rs.segments[k].length_m < 0.0) reverse_m -= rs.segments[k].length_m;
  return reverse_m;
}

double reverse_length(const PiecewisePath& path) {
  double reverse_m = 0.0;
  for (const auto& piece : path) reverse_m += reverse_length(piece.rs);
  return reverse_m;
}

double manoeuvre_cost(const PiecewisePath& path, const ManoeuvreCost& c) {
  if (c.is_length()) return cost(path);
  std::vector<double> stretches_m;
  if (c.long_reverse_penalty > 0.0)
    for (const ReverseStretch& s : reverse_stretches(path)) stretches_m.push_back(s.length_m);
  return c.of(cost(path), c.reverse_factor != 1.0 ? reverse_length(path) : 0.0, c.cusp_penalty_m > 0.0 ? cusps(path) : 0,
              stretches_m);
}

namespace {
// Calls f(place where the segment begins, segment) for every segment of the path, in order.
template <class F>
void for_each_segment(const PiecewisePath& path, F&& f) {
  for (std::size_t p = 0; p < path.size(); ++p) {
    double along_m = 0.0;
    for (int k = 0; k < path[p].rs.segment_count; ++k) {
      const RsSegment& seg = path[p].rs.segments[static_cast<std::size_t>(k)];
      f(PathPlace{p, along_m}, seg);
      along_m += std::abs(seg.length_m);
    }
  }
}
}  // namespace

std::vector<ReverseStretch> reverse_stretches(const PiecewisePath& path) {
  std::vector<ReverseStretch> out;
  bool open = false;
  for_each_segment(path, [&](PathPlace at, const RsSegment& seg) {
    if (seg.length_m < 0.0) {
      if (!open) out.push_back({at, at, 0.0}), open = true;
      out.back().length_m -= seg.length_m;
      out.back().last = {at.piece, at.along_m - seg.length_m};
    } else if (seg.length_m >= kSliverM) {
      open = false;
    }
  });
  return out;
}

PathPlace place_in_stretch(const PiecewisePath& path, const ReverseStretch& stretch, double reverse_m) {
  PathPlace found = stretch.last;
  bool inside = false, done = false;
  double left_m = reverse_m;
  for_each_segment(path, [&](PathPlace at, const RsSegment& seg) {
    if (done) return;
    if (at.piece == stretch.first.piece && at.along_m == stretch.first.along_m) inside = true;
    if (!inside || seg.length_m >= 0.0) return;
    if (-seg.length_m >= left_m) {
      found = {at.piece, at.along_m + left_m};
      done = true;
    }
    left_m += seg.length_m;
  });
  return found;
}

PiecewisePath optimize_dijkstra(const PiecewisePath& input, MotionChecker& motion, const ManoeuvreCost& manoeuvre) {
  const PiecewisePath pieces = split_at_cusps(input, motion.rs());
  if (pieces.empty()) return input;
  // Algorithm 3, line 1: tips are init, the cusp nodes and the goal. tip_piece[k]
  // is the index of the first piece after tip k.
  std::vector<std::size_t> tip_piece{0};
  for (std::size_t i = 1; i < pieces.size(); ++i)
    if (first_direction(pieces[i]) != first_direction(pieces[i - 1])) tip_piece.push_back(i);
  tip_piece.push_back(pieces.size());
  const std::size_t n = tip_piece.size();
  auto tip_pose = [&](std::size_t k) {
    return tip_piece[k] < pieces.size() ? pieces[tip_piece[k]].start : end_pose(pieces, motion.rs());
  };
  // A state is a tip, and with a cusp penalty also the gear it was reached in
  // (leaving it in the other gear is a cusp). Without one, gears do not matter:
  // one state per tip, the paper's algorithm exactly.
  const bool by_gear = manoeuvre.cusp_penalty_m > 0.0;
  const std::size_t per_tip = by_gear ? 3 : 1;
  auto state = [&](std::size_t tip, int gear) { return tip * per_tip + (by_gear ? static_cast<std::size_t>(gear) : 0); };
  auto gear_of = [&](std::size_t st) { return by_gear ? static_cast<int>(st % per_tip) : kNoGear; };
  // The cost of leaving a state along an RS path: its length (reverse_m of it in reverse),
  // and its cusps, counting one where it starts in a gear other than the state's.
  auto edge_cost = [&](std::size_t from_state, double length_m, double reverse_m, const Gears& g, int* arrive_gear) {
    *arrive_gear = g.last != kNoGear ? g.last : gear_of(from_state);
    const int at = gear_of(from_state);
    const int turns = by_gear ? g.cusps + (at != kNoGear && g.first != kNoGear && g.first != at ? 1 : 0) : 0;
    return manoeuvre.of(length_m, reverse_m, turns);
  };

  struct Via {
    std::size_t from = 0;  // a state
    bool shortcut = false;  // an RS shortcut, or the original stretch
    RsPath rs;
  };
  const std::size_t states = n * per_tip;
  std::vector<double> ccost(states, std::numeric_limits<double>::infinity());
  std::vector<Via> via(states);
  std::vector<bool> done(states, false);
  // A shortcut that cannot beat the tip's cost in either gear it can arrive in cannot help
  // (a tip after init is reached in a gear: paths to it have length).
  auto worst_at = [&](std::size_t tip) {
    return by_gear ? std::max(ccost[state(tip, 0)], ccost[state(tip, 1)]) : ccost[tip];
  };
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> pq;
  const std::size_t start = state(0, kNoGear);
  ccost[start] = 0.0;
  pq.push({0.0, start});  // lines 2-3
  std::size_t goal_state = states;
  // Lines 4-20. The paper pushes a tip once (its visited flag); we let a
  // cheaper cost push it again and skip stale entries, the usual Dijkstra.
  while (!pq.empty()) {
    const auto [c_i, si] = pq.top();
    pq.pop();
    if (done[si]) continue;
    done[si] = true;
    const std::size_t i = si / per_tip;
    if (i == n - 1) {
      goal_state = si;
      break;
    }
    const core::Pose from = tip_pose(i);
    for (std::size_t j = i + 1; j < n; ++j) {
      auto relax = [&](double c, int gear, Via v) {
        const std::size_t sj = state(j, gear);
        if (c < ccost[sj]) {
          ccost[sj] = c;
          via[sj] = std::move(v);
          pq.push({c, sj});
        }
      };
      int gear = kNoGear;
      if (j == i + 1) {  // the original stretch: known collision-free, one gear
        double stretch = 0.0;
        for (std::size_t p = tip_piece[i]; p < tip_piece[j]; ++p) stretch += pieces[p].rs.length_m;
        const int g = gear_index(first_direction(pieces[tip_piece[i]]));
        const double reverse_m = g == gear_index(core::Direction::reverse) ? stretch : 0.0;
        const double c = edge_cost(si, stretch, reverse_m, {0, g, g}, &gear);  // sets gear: before relax reads it
        relax(c_i + c, gear, {si, false, {}});
      }
      const core::Pose to = tip_pose(j);
      if (c_i + motion.rs().lower_bound(from, to) >= worst_at(j)) continue;  // cannot improve
      // With a manoeuvre cost, the cheapest word rather than the shortest.
      RsPath shortcut = manoeuvre.is_length() ? motion.solve(from, to) : motion.solve_cheapest(from, to, manoeuvre);
      if (c_i + shortcut.length_m >= worst_at(j)) continue;
      const double c = edge_cost(si, shortcut.length_m, reverse_length(shortcut), gears_of(shortcut), &gear);
      if (c_i + c >= ccost[state(j, gear)]) continue;
      if (!motion.piece_free(from, shortcut)) continue;  // lines 9-11
      relax(c_i + c, gear, {si, true, shortcut});
    }
  }
  // Lines 21-26: walk back from the goal tip.
  std::vector<std::size_t> chain{goal_state};
  while (chain.back() != start) chain.push_back(via[chain.back()].from);
  std::reverse(chain.begin(), chain.end());
  PiecewisePath out;
  for (std::size_t k = 1; k < chain.size(); ++k) {
    const std::size_t sj = chain[k], j = sj / per_tip, from_tip = via[sj].from / per_tip;
    if (via[sj].shortcut) out.push_back({tip_pose(from_tip), via[sj].rs});
    else out.insert(out.end(), pieces.begin() + static_cast<std::ptrdiff_t>(tip_piece[from_tip]),
                    pieces.begin() + static_cast<std::ptrdiff_t>(tip_piece[j]));
  }
  // Line 27: keep the better of the two.
  return manoeuvre_cost(out, manoeuvre) <= manoeuvre_cost(input, manoeuvre) ? out : input;
}

PiecewisePath optimize_smart(const PiecewisePath& input, MotionChecker& motion) {
  if (input.size() < 2) return input;
  // Nodes 0..n: the start of each piece, then the goal.
  const std::size_t n = input.size();
  std::vector<core::Pose> node(n + 1);
  std::vector<double> at(n + 1, 0.0);  // cumulative cost
  for (std::size_t i = 0; i < n; ++i) {
    node[i] = input[i].start;
    at[i + 1] = at[i] + input[i].rs.length_m;
  }
  node[n] = end_pose(input, motion.rs());

  std::vector<Piece> backwards;
  std::size_t current = n;
  while (current > 0) {
    bool joined = false;
    for (std::size_t k = 0; k + 1 < current && !joined; ++k) {
      const double stretch = at[current] - at[k];
      if (motion.rs().lower_bound(node[k], node[current]) > stretch) continue;
      const RsPath shortcut = motion.solve(node[k], node[current]);
      if (shortcut.length_m > stretch || !motion.piece_free(node[k], shortcut)) continue;
      backwards.push_back({node[k], shortcut});
      current = k;
      joined = true;
    }
    if (!joined) {
      backwards.push_back(input[current - 1]);
      --current;
    }
  }
  PiecewisePath out(backwards.rbegin(), backwards.rend());
  return cost(out) <= cost(input) ? out : input;
}

PiecewisePath reversed(const PiecewisePath& path, const ReedsShepp& rs) {
  PiecewisePath out;
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    Piece piece{rs.pose_at(it->start, it->rs, it->rs.length_m), {}};
    piece.rs.length_m = it->rs.length_m;
    piece.rs.segment_count = it->rs.segment_count;
    for (int i = 0; i < it->rs.segment_count; ++i) {
      const RsSegment& seg = it->rs.segments[static_cast<std::size_t>(it->rs.segment_count - 1 - i)];
      piece.rs.segments[static_cast<std::size_t>(i)] = {seg.kind, -seg.length_m};
    }
    out.push_back(piece);
  }
  return out;
}

}  // namespace parkstack::planner
