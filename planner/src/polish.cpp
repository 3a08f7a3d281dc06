// The waypoint polish (optimize.hpp): moves and shortcuts kept when cheaper.
#include <algorithm>
#include <cmath>

#include "parkstack/core/random.hpp"
#include "parkstack/planner/optimize.hpp"

namespace parkstack::planner {

namespace {

constexpr double kMaxPieceM = 1.0;         // pieces are cut to this, so that there are waypoints to move
constexpr double kShortcutShare = 0.25;    // of the tries join two waypoints; the rest move one
constexpr double kStepFirstM = 0.5, kStepLastM = 0.02;      // spread of a move in x and y
constexpr double kTurnFirstRad = 0.25, kTurnLastRad = 0.01;  // and in heading
constexpr double kMinGain_m = 1e-9;        // the least gain a try must bring

// Every piece cut into equal pieces of at most max_m.
PiecewisePath cut(const PiecewisePath& path, double max_m, const ReedsShepp& rs) {
  PiecewisePath out;
  for (const Piece& piece : path) {
    const int parts = std::max(1, static_cast<int>(std::ceil(piece.rs.length_m / max_m)));
    const double part_m = piece.rs.length_m / parts;
    for (int k = 0; k < parts; ++k) {
      const double from = k * part_m, to = k + 1 == parts ? piece.rs.length_m : (k + 1) * part_m;
      out.push_back({rs.pose_at(piece.start, piece.rs, from), sub_path(piece.rs, from, to)});
    }
  }
  return out;
}

// Geometric from first to last as progress goes from 0 to 1.
double shrink(double first, double last, double progress) { return first * std::pow(last / first, progress); }

// An index in [lo, hi].
std::size_t pick(core::Rng& rng, std::size_t lo, std::size_t hi) {
  return lo + static_cast<std::size_t>(rng.next() % (hi - lo + 1));
}

}  // namespace

PiecewisePath polish(const PiecewisePath& path, MotionChecker& motion, int tries, const ManoeuvreCost& manoeuvre,
                     std::uint64_t seed) {
  if (path.empty() || tries <= 0) return path;
  const ReedsShepp& rs = motion.rs();
  PiecewisePath pieces = cut(split_at_cusps(path, rs), kMaxPieceM, rs);
  const core::Pose goal = end_pose(pieces, rs);
  // Waypoint k is the start of piece k; the last, the goal, is after them.
  auto waypoint = [&](std::size_t k) { return k < pieces.size() ? pieces[k].start : goal; };
  core::Rng rng(seed);
  double best = manoeuvre_cost(pieces, manoeuvre);
  PiecewisePath trial;
  for (int t = 0; t < tries && pieces.size() >= 2; ++t) {
    const std::size_t n = pieces.size();
    trial = pieces;
    std::size_t first = 0, last = 0;  // the pieces of trial to check: [first, last)
    const bool shortcut = rng.uniform01() < kShortcutShare;
    if (shortcut) {  // waypoints i < j, j >= i + 2, joined by one RS path
      const std::size_t i = pick(rng, 0, n - 2), j = pick(rng, i + 2, n);
      const Piece joined{waypoint(i), motion.solve_cheapest(waypoint(i), waypoint(j), manoeuvre)};
      trial.erase(trial.begin() + static_cast<std::ptrdiff_t>(i), trial.begin() + static_cast<std::ptrdiff_t>(j));
      trial.insert(trial.begin() + static_cast<std::ptrdiff_t>(i), joined);
      first = i, last = i + 1;
    } else {  // waypoint i in (0, n) moved, the two pieces beside it solved again
      const std::size_t i = pick(rng, 1, n - 1);
      const double progress = tries > 1 ? static_cast<double>(t) / (tries - 1) : 0.0;
      const double step_m = shrink(kStepFirstM, kStepLastM, progress);
      const double turn_rad = shrink(kTurnFirstRad, kTurnLastRad, progress);
      const core::Pose w = pieces[i].start;
      const core::Pose moved{w.x + step_m * rng.normal(), w.y + step_m * rng.normal(),
                             core::normalize_angle(w.heading + turn_rad * rng.normal())};
      trial[i - 1] = {waypoint(i - 1), motion.solve_cheapest(waypoint(i - 1), moved, manoeuvre)};
      trial[i] = {moved, motion.solve_cheapest(moved, waypoint(i + 1), manoeuvre)};
      first = i - 1, last = i + 1;
    }
    const double c = manoeuvre_cost(trial, manoeuvre);
    if (c >= best - kMinGain_m) continue;
    bool free = true;
    for (std::size_t k = first; k < last && free; ++k) free = motion.piece_free(trial[k]);
    if (!free) continue;
    pieces.swap(trial);
    best = c;
  }
  return pieces;
}

}  // namespace parkstack::planner
