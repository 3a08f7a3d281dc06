#pragma once
// Reeds-Shepp steering and cost, solved by our own solver (the default;
// src/rs_words.hpp, checked against OMPL's) or by OMPL's
// ReedsSheppStateSpace, and sampled here in closed form (a path is solved
// once, never per sample). Lengths are in metres (OMPL's are in turning radii).
#include <array>
#include <cmath>
#include <memory>
#include <tuple>
#include <vector>

#include "parkstack/planner/manoeuvre_cost.hpp"
#include "parkstack/core/path.hpp"
#include "parkstack/core/pose.hpp"

namespace parkstack::planner {

struct RsSegment {
  enum class Kind { left, straight, right };
  Kind kind = Kind::straight;
  double length_m = 0.0;  // signed: negative is driven in reverse
};

struct RsPath {
  std::array<RsSegment, 5> segments{};
  int segment_count = 0;
  double length_m = 0.0;
};

/// Which solver finds the shortest word: ours, or OMPL's (the oracle it is tested against).
enum class RsSolver { ours, ompl };

/// A pose with its heading's cosine and sine, for a caller that bounds one pose
/// against many (NearNodes): each sine and cosine is computed once.
struct PoseTrig {
  core::Pose pose;
  double cos_heading, sin_heading;
  explicit PoseTrig(const core::Pose& p) : pose(p), cos_heading(std::cos(p.heading)), sin_heading(std::sin(p.heading)) {}
  /// Given them (the caller worked them out for p.heading, exactly as the above would).
  PoseTrig(const core::Pose& p, double cos_h, double sin_h) : pose(p), cos_heading(cos_h), sin_heading(sin_h) {}
};

class ReedsShepp {
 public:
  explicit ReedsShepp(double turning_radius_m, RsSolver solver = RsSolver::ours);
  ~ReedsShepp();
  ReedsShepp(const ReedsShepp&) = delete;
  ReedsShepp& operator=(const ReedsShepp&) = delete;

  /// The shortest Reeds-Shepp path from a to b.
  RsPath solve(const core::Pose& a, const core::Pose& b) const;
  /// solve(a, b) when its length is below bound_m; else a path of no segments
  /// and infinite length (ours stops early, as distance_below does).
  RsPath solve_below(const core::Pose& a, const core::Pose& b, double bound_m) const;
  /// solve and solve_below given cos and sin of a's heading (PoseTrig's), which a caller
  /// that keeps them need not have worked out again: the same paths.
  RsPath solve(const PoseTrig& a, const core::Pose& b) const;
  RsPath solve_below(const PoseTrig& a, const core::Pose& b, double bound_m) const;
  /// The cheapest path by the manoeuvre's cost (not in Reeds & Shepp: the optimisation's
  /// and the polish's connection; rs_words.hpp says which words it weighs). OMPL's solver
  /// knows no such cost: with it, solve(a, b).
  RsPath solve_cheapest(const core::Pose& a, const core::Pose& b, const ManoeuvreCost& cost) const;
  double distance(const core::Pose& a, const core::Pose& b) const;
  /// distance(a, b) when it is below bound_m, else infinity. Ours stops
  /// computing a word as soon as a part of it reaches the bound, so this is
  /// the cheap question "can this connection beat the best so far?".
  double distance_below(const core::Pose& a, const core::Pose& b, double bound_m) const;

  /// The pose reached after driving arc length s (m, 0 <= s <= path length) along the path from a.
  core::Pose pose_at(const core::Pose& a, const RsPath& path, double s) const;
  /// Appends points along the path from a, at most step_m apart, every segment
  /// end included (a cusp appears twice, once for each direction). The first
  /// point is a itself unless skip_first.
  void sample(const core::Pose& a, const RsPath& path, double step_m, std::vector<core::PathPoint>& out,
              bool skip_first = false) const;

  double turning_radius() const { return rho_; }
  /// A lower bound on distance(a, b) that costs no solve: the straight-line
  /// distance, the arc needed to turn the heading, and the length needed to
  /// move as far sideways of either pose's heading as the other lies.
  double lower_bound(const core::Pose& a, const core::Pose& b) const { return lower_bound(PoseTrig(a), PoseTrig(b)); }
  double lower_bound(const PoseTrig& a, const PoseTrig& b) const;
  /// Two of lower_bound()'s terms, as it works them out (NearNodes leaves nodes out by
  /// them before their bound): the turn between two headings at 1/rho per metre, and
  /// how far a point (dx, dy) away lies sideways of a pose's line of heading.
  double turn_term_m(double heading_a, double heading_b) const {
    return rho_ * core::heading_difference(heading_a, heading_b);
  }
  static double sideways_m(const PoseTrig& line, double dx, double dy) {
    return std::abs(-line.sin_heading * dx + line.cos_heading * dy);
  }
  /// A sideways offset from which the bound's sideways term alone reaches length_m: a
  /// pose pair whose offset (either pose's from the other's heading) is at least this
  /// has lower_bound() >= length_m, as worked out (widened far past the rounding).
  double offset_reaching(double length_m) const;

 private:
  struct Impl;
  double rho_;
  RsSolver solver_;
  std::unique_ptr<Impl> impl_;
};

/// Advances pose p by signed arc length u along a segment of the given kind.
core::Pose advance(const core::Pose& p, RsSegment::Kind kind, double u, double rho);
/// The same, given cos and sin of the start's heading (a caller advancing one pose many ways has them).
core::Pose advance(const PoseTrig& from, RsSegment::Kind kind, double u, double rho);
/// The same with the end heading's cosine and sine, which the arc's closed form works
/// out anyway (the heading is not normalised: normalised() does that).
PoseTrig advance_trig(const PoseTrig& from, RsSegment::Kind kind, double u, double rho);
/// The pose with its heading normalised; the cosine and sine are kept when that
/// leaves the heading as it was, else worked out again (to the bit as PoseTrig's).
PoseTrig normalised(const PoseTrig& p);

/// Poses along a path at arc lengths that never decrease from one call to the
/// next, each advanced from the start of its own segment: one pass along the
/// path, where pose_at() drives every segment before s again for each pose.
class PathWalk {
 public:
  PathWalk(const core::Pose& from, const RsPath& path, double rho) : path_(path), rho_(rho), segment_start_(from) {}
  /// The same, given cos and sin of from's heading.
  PathWalk(const PoseTrig& from, const RsPath& path, double rho) : path_(path), rho_(rho), segment_start_(from) {}
  /// The pose after arc length s (heading normalised); s >= the previous call's.
  core::Pose at(double s) { return at_trig(s).pose; }
  /// The same with its heading's cosine and sine.
  PoseTrig at_trig(double s);

 private:
  const RsPath& path_;
  double rho_;
  PoseTrig segment_start_;  // with its sine and cosine: each stop computes only its own
  double segment_begin_s_ = 0.0;
  int segment_ = 0;
};

}  // namespace parkstack::planner

namespace parkstack::planner {

/// The part of a path between arc lengths s0 and s1 (0 <= s0 <= s1 <= length), exactly.
RsPath sub_path(const RsPath& path, double s0, double s1);
/// Arc lengths at which the direction of travel changes (cusps), in order: at most one
/// between two segments, so held in place (a steer asks for them every iteration).
struct CuspArcLengths {
  std::array<double, std::tuple_size_v<decltype(RsPath::segments)> - 1> at{};
  int count = 0;
  const double* begin() const { return at.data(); }
  const double* end() const { return at.data() + count; }
  std::size_t size() const { return static_cast<std::size_t>(count); }
  bool empty() const { return count == 0; }
};
CuspArcLengths cusp_arc_lengths(const RsPath& path);

}  // namespace parkstack::planner
