#include "parkstack/planner/reeds_shepp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include "rs_words.hpp"

namespace parkstack::planner {

namespace ob = ompl::base;

struct ReedsShepp::Impl {
  explicit Impl(double rho) : space(std::make_shared<ob::ReedsSheppStateSpace>(rho)), from(space), to(space) {}
  std::shared_ptr<ob::ReedsSheppStateSpace> space;
  ob::ScopedState<ob::SE2StateSpace> from, to;  // reused: no allocation per solve
};

ReedsShepp::ReedsShepp(double turning_radius_m, RsSolver solver)
    : rho_(turning_radius_m), solver_(solver), impl_(std::make_unique<Impl>(turning_radius_m)) {}
ReedsShepp::~ReedsShepp() = default;

namespace {

// b seen from a, in turning radii (OMPL's reedsShepp(state1, state2) frame).
struct Relative {
  double x, y, phi;
};
Relative relative(const PoseTrig& a, const core::Pose& b, double rho) {
  const double dx = b.x - a.pose.x, dy = b.y - a.pose.y, c = a.cos_heading, s = a.sin_heading;
  return {(c * dx + s * dy) / rho, (-s * dx + c * dy) / rho, b.heading - a.pose.heading};
}
Relative relative(const core::Pose& a, const core::Pose& b, double rho) { return relative(PoseTrig(a), b, rho); }

RsSegment::Kind kind_of(rs::Turn turn) {
  switch (turn) {
    case rs::Turn::left:
      return RsSegment::Kind::left;
    case rs::Turn::right:
      return RsSegment::Kind::right;
    case rs::Turn::straight:
      break;
  }
  return RsSegment::Kind::straight;
}

// The word as a path in metres; none (a bound nothing beat, or non-finite input): infinite length.
RsPath path_of(const rs::Word& word, double rho) {
  RsPath out;
  if (word.type < 0) {
    out.length_m = std::numeric_limits<double>::infinity();
    return out;
  }
  const rs::WordType& type = rs::kWordTypes[static_cast<std::size_t>(word.type)];
  for (int i = 0; i < type.count; ++i) {
    const double l = word.lengths[static_cast<std::size_t>(i)];
    if (l == 0.0) continue;
    out.segments[static_cast<std::size_t>(out.segment_count++)] = {kind_of(type.turns[static_cast<std::size_t>(i)]),
                                                                    l * rho};
  }
  out.length_m = word.length * rho;
  return out;
}

}  // namespace

RsPath ReedsShepp::solve(const PoseTrig& a, const core::Pose& b) const {
  if (solver_ != RsSolver::ours) return solve(a.pose, b);
  const Relative r = relative(a, b, rho_);
  return path_of(rs::shortest_word(r.x, r.y, r.phi), rho_);
}

RsPath ReedsShepp::solve(const core::Pose& a, const core::Pose& b) const {
  if (solver_ == RsSolver::ours) return solve(PoseTrig(a), b);
  RsPath out;
  impl_->from->setXY(a.x, a.y);
  impl_->from->setYaw(a.heading);
  impl_->to->setXY(b.x, b.y);
  impl_->to->setYaw(b.heading);
  const auto rs = impl_->space->reedsShepp(impl_->from.get(), impl_->to.get());
  for (int i = 0; i < 5; ++i) {
    const auto type = rs.type_[i];
    if (type == ob::ReedsSheppStateSpace::RS_NOP || rs.length_[i] == 0.0) continue;
    const RsSegment::Kind kind = type == ob::ReedsSheppStateSpace::RS_LEFT     ? RsSegment::Kind::left
                                 : type == ob::ReedsSheppStateSpace::RS_RIGHT  ? RsSegment::Kind::right
                                                                               : RsSegment::Kind::straight;
    out.segments[static_cast<std::size_t>(out.segment_count++)] = {kind, rs.length_[i] * rho_};
  }
  out.length_m = rs.totalLength_ * rho_;
  return out;
}

RsPath ReedsShepp::solve_cheapest(const core::Pose& a, const core::Pose& b, const ManoeuvreCost& cost) const {
  if (solver_ != RsSolver::ours || cost.is_length()) return solve(a, b);
  const Relative r = relative(a, b, rho_);
  return path_of(rs::shortest_word(r.x, r.y, r.phi, std::numeric_limits<double>::infinity(), cost.cusp_penalty_m / rho_,
                                   cost.reverse_factor),
                 rho_);
}

double ReedsShepp::distance(const core::Pose& a, const core::Pose& b) const {
  if (solver_ == RsSolver::ours) {
    const Relative r = relative(a, b, rho_);
    return rs::shortest_word(r.x, r.y, r.phi).length * rho_;
  }
  return solve(a, b).length_m;
}

RsPath ReedsShepp::solve_below(const core::Pose& a, const core::Pose& b, double bound_m) const {
  return solve_below(PoseTrig(a), b, bound_m);
}

RsPath ReedsShepp::solve_below(const PoseTrig& a, const core::Pose& b, double bound_m) const {
  if (solver_ == RsSolver::ours) {
    const Relative r = relative(a, b, rho_);
    RsPath path = path_of(rs::shortest_word(r.x, r.y, r.phi, bound_m / rho_), rho_);
    if (!(path.length_m < bound_m)) path = path_of({}, rho_);  // rounding at the bound
    return path;
  }
  const RsPath path = solve(a.pose, b);
  return path.length_m < bound_m ? path : path_of({}, rho_);
}

double ReedsShepp::distance_below(const core::Pose& a, const core::Pose& b, double bound_m) const {
  if (solver_ == RsSolver::ours) {
    const Relative r = relative(a, b, rho_);
    const rs::Word word = rs::shortest_word(r.x, r.y, r.phi, bound_m / rho_);
    const double length = word.length * rho_;
    return word.type >= 0 && length < bound_m ? length : std::numeric_limits<double>::infinity();
  }
  const double length = solve(a, b).length_m;
  return length < bound_m ? length : std::numeric_limits<double>::infinity();
}

PoseTrig advance_trig(const PoseTrig& from, RsSegment::Kind kind, double u, double rho) {
  // Closed-form arcs, the same conventions as OMPL's interpolate().
  const core::Pose& p = from.pose;
  switch (kind) {
    case RsSegment::Kind::left: {
      const double h = p.heading + u / rho, c = std::cos(h), s = std::sin(h);
      return {{p.x + rho * (s - from.sin_heading), p.y - rho * (c - from.cos_heading), h}, c, s};
    }
    case RsSegment::Kind::right: {
      const double h = p.heading - u / rho, c = std::cos(h), s = std::sin(h);
      return {{p.x - rho * (s - from.sin_heading), p.y + rho * (c - from.cos_heading), h}, c, s};
    }
    case RsSegment::Kind::straight:
      break;
  }
  return {{p.x + u * from.cos_heading, p.y + u * from.sin_heading, p.heading}, from.cos_heading, from.sin_heading};
}

core::Pose advance(const PoseTrig& from, RsSegment::Kind kind, double u, double rho) {
  return advance_trig(from, kind, u, rho).pose;
}

PoseTrig normalised(const PoseTrig& p) {
  const double heading = core::normalize_angle(p.pose.heading);
  if (heading == p.pose.heading) return p;
  return PoseTrig({p.pose.x, p.pose.y, heading});
}

core::Pose advance(const core::Pose& p, RsSegment::Kind kind, double u, double rho) {
  return advance(PoseTrig(p), kind, u, rho);
}

PoseTrig PathWalk::at_trig(double s) {
  while (segment_ < path_.segment_count - 1 &&
         s > segment_begin_s_ + std::abs(path_.segments[static_cast<std::size_t>(segment_)].length_m)) {
    const RsSegment& seg = path_.segments[static_cast<std::size_t>(segment_)];
    segment_start_ = advance_trig(segment_start_, seg.kind, seg.length_m, rho_);
    segment_begin_s_ += std::abs(seg.length_m);
    ++segment_;
  }
  if (path_.segment_count == 0) return normalised(segment_start_);
  const RsSegment& seg = path_.segments[static_cast<std::size_t>(segment_)];
  const double run = std::clamp(s - segment_begin_s_, 0.0, std::abs(seg.length_m));
  return normalised(advance_trig(segment_start_, seg.kind, std::copysign(run, seg.length_m), rho_));
}

core::Pose ReedsShepp::pose_at(const core::Pose& a, const RsPath& path, double s) const {
  core::Pose p = a;
  for (int i = 0; i < path.segment_count && s > 0.0; ++i) {
    const RsSegment& seg = path.segments[static_cast<std::size_t>(i)];
    const double run = std::min(s, std::abs(seg.length_m));
    p = advance(p, seg.kind, std::copysign(run, seg.length_m), rho_);
    s -= run;
  }
  p.heading = core::normalize_angle(p.heading);
  return p;
}

void ReedsShepp::sample(const core::Pose& a, const RsPath& path, double step_m, std::vector<core::PathPoint>& out,
                        bool skip_first) const {
  core::Pose start = a;
  bool first = !skip_first;
  if (path.segment_count == 0 && first) out.push_back({a, core::Direction::forward, 0.0});
  for (int i = 0; i < path.segment_count; ++i) {
    const RsSegment& seg = path.segments[static_cast<std::size_t>(i)];
    const auto dir = seg.length_m < 0.0 ? core::Direction::reverse : core::Direction::forward;
    const double curvature = seg.kind == RsSegment::Kind::left    ? 1.0 / rho_
                             : seg.kind == RsSegment::Kind::right ? -1.0 / rho_
                                                                  : 0.0;
    const double len = std::abs(seg.length_m);
    const int n = std::max(1, static_cast<int>(std::ceil(len / step_m)));
    // A segment's first point is the previous segment's last one: repeat it only
    // where the direction changes, so every cusp carries both directions.
    const bool cusp = !out.empty() && i > 0 && out.back().direction != dir;
    if (first || cusp) out.push_back({{start.x, start.y, core::normalize_angle(start.heading)}, dir, curvature});
    first = false;
    for (int k = 1; k <= n; ++k) {
      const double u = std::copysign(len * k / n, seg.length_m);
      core::Pose p = advance(start, seg.kind, u, rho_);
      p.heading = core::normalize_angle(p.heading);
      out.push_back({p, dir, curvature});
    }
    start = advance(start, seg.kind, seg.length_m, rho_);
  }
}

namespace {
// The least length of a path that moves `lateral_m` sideways of its start's
// heading. Heading turns at most 1/rho per metre driven (either way), so after
// s metres the sideways rate |sin(heading)| is at most sin(min(s / rho, pi / 2)):
// a path of length L moves at most rho (1 - cos(L / rho)) sideways while
// L <= pi rho / 2, and one metre per metre after that. This inverts it.
double length_to_move_sideways(double lateral_m, double rho) {
  if (lateral_m <= rho) return rho * std::acos(1.0 - lateral_m / rho);
  return 0.5 * std::numbers::pi * rho + (lateral_m - rho);
}
}  // namespace

double ReedsShepp::lower_bound(const PoseTrig& a, const PoseTrig& b) const {
  // The straight line; the heading's turn at 1/rho per metre; and how far each
  // pose lies sideways of the other's heading (the path reversed is as long).
  const double dx = b.pose.x - a.pose.x, dy = b.pose.y - a.pose.y;
  const double lateral_m = std::max(sideways_m(a, dx, dy), sideways_m(b, dx, dy));
  const double others = std::max(std::sqrt(dx * dx + dy * dy), turn_term_m(a.pose.heading, b.pose.heading));
  // acos(1 - t) <= (pi / 2) sqrt(t) on [0, 1], so the sideways length is at most
  // (pi / 2) sqrt(lateral rho): when that does not exceed the others the acos
  // cannot change the maximum, and is not computed.
  if (lateral_m <= rho_ && 0.5 * std::numbers::pi * std::sqrt(lateral_m * rho_) <= others) return others;
  return std::max(others, length_to_move_sideways(lateral_m, rho_));
}

double ReedsShepp::offset_reaching(double length_m) const {
  // length_to_move_sideways inverted: rho (1 - cos(l / rho)) up to a quarter turn, then
  // straight on. Widened relatively by 1e-9 (and 1e-12 m): at an offset that far past it
  // the acos (or the straight) exceeds l by far more than its rounding, and so does the
  // bound's sqrt shortcut, which returns a term at least as large.
  const double quarter_m = 0.5 * std::numbers::pi * rho_;
  const double exact_m = length_m <= quarter_m ? rho_ * (1.0 - std::cos(length_m / rho_)) : rho_ + (length_m - quarter_m);
  return exact_m * (1.0 + 1e-9) + 1e-12;
}

}  // namespace parkstack::planner

namespace parkstack::planner {

RsPath sub_path(const RsPath& path, double s0, double s1) {
  RsPath out;
  double at = 0.0;
  for (int i = 0; i < path.segment_count; ++i) {
    const RsSegment& seg = path.segments[static_cast<std::size_t>(i)];
    const double len = std::abs(seg.length_m);
    const double lo = std::max(s0, at), hi = std::min(s1, at + len);
    if (hi > lo) out.segments[static_cast<std::size_t>(out.segment_count++)] = {seg.kind, std::copysign(hi - lo, seg.length_m)};
    at += len;
  }
  out.length_m = std::max(0.0, s1 - s0);
  return out;
}

CuspArcLengths cusp_arc_lengths(const RsPath& path) {
  CuspArcLengths out;
  double at = 0.0;
  for (int i = 0; i < path.segment_count; ++i) {
    const double len = path.segments[static_cast<std::size_t>(i)].length_m;
    if (i > 0 && (len < 0.0) != (path.segments[static_cast<std::size_t>(i - 1)].length_m < 0.0))
      out.at[static_cast<std::size_t>(out.count++)] = at;
    at += std::abs(len);
  }
  return out;
}

}  // namespace parkstack::planner
