#include "parkstack/planner/optimize.hpp"

#include <algorithm>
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
    std::vector<double> cuts = cusp_arc_lengths(piece.rs);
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
}  // namespace

PiecewisePath optimize_dijkstra(const PiecewisePath& input, MotionChecker& motion) {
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

  struct Via {
    std::size_t from = 0;
    bool shortcut = false;  // an RS shortcut, or the original stretch
    RsPath rs;
  };
  std::vector<double> ccost(n, std::numeric_limits<double>::infinity());
  std::vector<Via> via(n);
  std::vector<bool> done(n, false);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> pq;
  ccost[0] = 0.0;
  pq.push({0.0, 0});  // lines 2-3
  // Lines 4-20. The paper pushes a tip once (its visited flag); we let a
  // cheaper cost push it again and skip stale entries, the usual Dijkstra.
  while (!pq.empty()) {
    const auto [c_i, i] = pq.top();
    pq.pop();
    if (done[i]) continue;
    done[i] = true;
    if (i == n - 1) break;
    const core::Pose from = tip_pose(i);
    for (std::size_t j = i + 1; j < n; ++j) {
      auto relax = [&](double c, Via v) {
        if (c < ccost[j]) {
          ccost[j] = c;
          via[j] = std::move(v);
          pq.push({c, j});
        }
      };
      if (j == i + 1) {  // the original stretch: known collision-free
        double stretch = 0.0;
        for (std::size_t p = tip_piece[i]; p < tip_piece[j]; ++p) stretch += pieces[p].rs.length_m;
        relax(c_i + stretch, {i, false, {}});
      }
      const core::Pose to = tip_pose(j);
      if (c_i + motion.rs().lower_bound(from, to) >= ccost[j]) continue;  // cannot improve
      RsPath shortcut = motion.solve(from, to);
      if (c_i + shortcut.length_m >= ccost[j]) continue;
      if (!motion.piece_free(from, shortcut)) continue;  // lines 9-11
      relax(c_i + shortcut.length_m, {i, true, shortcut});
    }
  }
  // Lines 21-26: walk back from the goal tip.
  std::vector<std::size_t> chain{n - 1};
  while (chain.back() != 0) chain.push_back(via[chain.back()].from);
  std::reverse(chain.begin(), chain.end());
  PiecewisePath out;
  for (std::size_t k = 1; k < chain.size(); ++k) {
    const std::size_t j = chain[k];
    if (via[j].shortcut) out.push_back({tip_pose(via[j].from), via[j].rs});
    else out.insert(out.end(), pieces.begin() + static_cast<std::ptrdiff_t>(tip_piece[via[j].from]),
                    pieces.begin() + static_cast<std::ptrdiff_t>(tip_piece[j]));
  }
  // Line 27: keep the better of the two.
  return cost(out) <= cost(input) ? out : input;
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
