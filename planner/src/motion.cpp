#include "parkstack/planner/motion.hpp"

#include "clearance_cache.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace parkstack::planner {

namespace {
// Between two checked poses every point of the car moves at most the sweep
// step, so it stays within half a step of one of them: a footprint grown by
// half a step, checked at the step, covers the whole swept area.
core::CarParams grown_by_half_step(core::CarParams car, double sweep_step_m) {
  car.safety_margin += 0.5 * sweep_step_m;
  return car;
}
}  // namespace

MotionChecker::MotionChecker(const core::Scenario& s, double sweep_step_m, RsSolver solver, int cover_discs,
                             int hull_run)
    : rs_(s.car.min_turning_radius, solver),
      checker_(grown_by_half_step(s.car, sweep_step_m), s.bounds, s.obstacles),
      // On an arc of radius rho a corner at distance r from the axle moves at
      // most (1 + r / rho) times the axle's arc length.
      arc_step_m_(sweep_step_m / (1.0 + checker_.corner_radius() / s.car.min_turning_radius)),
      straight_step_m_(sweep_step_m),
      hull_run_(std::max(1, hull_run)),
      growth_m_(static_cast<std::size_t>(hull_run_), -1.0) {
  // The footprint cut into cover_discs equal lengths, each covered by the disc about it.
  const core::FootprintBox& b = checker_.footprint();
  const int n = std::max(1, cover_discs);
  const double part_m = (b.x_max - b.x_min) / n;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d centre{b.x_min + (i + 0.5) * part_m, 0.5 * (b.y_min + b.y_max)};
    discs_.push_back({centre, 0.5 * std::hypot(part_m, b.y_max - b.y_min), 1.0 + centre.norm() / s.car.min_turning_radius});
  }
  clearance_ = std::make_unique<detail::ClearanceCache>(checker_, s.bounds);
  // The turning centre is rho to the left or right of the rear axle.
  for (const double x : {b.x_min, b.x_max})
    for (const double y : {b.y_min, b.y_max})
      farthest_corner_from_centre_m_ = std::max(
          {farthest_corner_from_centre_m_, std::hypot(x, y - s.car.min_turning_radius), std::hypot(x, y + s.car.min_turning_radius)});
}

MotionChecker::~MotionChecker() = default;

std::optional<MotionChecker::Contact> MotionChecker::first_contact(const PoseTrig& start, const RsPath& path) {
  return walk(start, path, false);
}

std::optional<MotionChecker::Contact> MotionChecker::walk(const PoseTrig& start, const RsPath& path,
                                                          bool first_segment_begun) {
  PoseTrig seg_start = start;
  const double rho = rs_.turning_radius();
  // Along the piece a disc's centre moves at most its speed per metre, so its
  // clearance changes no faster: a clear disc (distance d > radius) stays clear
  // for (d - radius) / speed metres, and a blocked one stays blocked for
  // (radius - d) / speed metres, in which the discs are not asked again. A pose
  // whose discs are all clear is free.
  double driven_m = 0.0;               // before the current segment
  double clear_until_m = -1.0;         // every pose up to here has a clear disc
  double ask_disc_at_m = 0.0;          // no clear disc before here
  for (int i = 0; i < path.segment_count; ++i) {
    const RsSegment& seg = path.segments[static_cast<std::size_t>(i)];
    const double len = std::abs(seg.length_m);
    const int n = poses_on(seg);
    if (i > 0 || !first_segment_begun) begin_segment(seg_start, seg, n, turn_of(seg));
    for (int k = 1; k <= n; ++k) {
      walk_to(k);
      const SweptPose& q = poses_[static_cast<std::size_t>(k)];
      const double at_m = driven_m + len * k / n;
      if (at_m <= clear_until_m) continue;
      if (at_m >= ask_disc_at_m) {
        double clear_for_m = std::numeric_limits<double>::infinity();
        for (const Disc& d : discs_) {
          const double margin_m = disc_margin_m(q, d);
          if (margin_m <= kDiscRoundingM) {
            ask_disc_at_m = at_m - margin_m / d.speed;  // this disc is blocked until then
            clear_for_m = -1.0;
            break;
          }
          clear_for_m = std::min(clear_for_m, (margin_m - kDiscRoundingM) / d.speed);
        }
        if (clear_for_m >= 0.0) {
          clear_until_m = at_m + clear_for_m;
          continue;
        }
      }
      // The footprint check, for this pose and the next ones of its run at once:
      // the first that touches, as checking them one by one finds it.
      const int last = std::min(n, k + hull_run_ - 1);
      walk_to(last);
      const int blocked = first_blocked(k, last);
      if (blocked > 0) return Contact{driven_m + len * (blocked - 1) / n, driven_m + len * blocked / n};
      k = last;  // free up to there
    }
    driven_m += len;
    if (i + 1 < path.segment_count) seg_start = PoseTrig(advance(seg_start, seg.kind, seg.length_m, rho));
  }
  return std::nullopt;
}

int MotionChecker::poses_on(const RsSegment& seg) const {
  const double step = seg.kind == RsSegment::Kind::straight ? straight_step_m_ : arc_step_m_;
  return std::max(1, static_cast<int>(std::ceil(std::abs(seg.length_m) / step)));
}

double MotionChecker::turn_of(const RsSegment& seg) {
  return seg.kind == RsSegment::Kind::left ? 1.0 : seg.kind == RsSegment::Kind::right ? -1.0 : 0.0;
}

double MotionChecker::disc_margin_m(const SweptPose& q, const Disc& d) {
  const Eigen::Vector2d centre{q.pose.x + q.c * d.centre.x() - q.s * d.centre.y(),
                               q.pose.y + q.s * d.centre.x() + q.c * d.centre.y()};
  return clearance_->lower_bound(centre) - d.radius_m;
}

bool MotionChecker::discs_clear(const SweptPose& q) {
  return std::ranges::all_of(discs_, [&](const Disc& d) { return disc_margin_m(q, d) > kDiscRoundingM; });
}

bool MotionChecker::piece_free_asking_first(const PoseTrig& from, const RsPath& path, double first_m) {
  // The segment that holds first_m, its start, and its pose nearest first_m, exactly
  // as the walk works them out; that pose's discs, then its footprint check. In the
  // first segment the walk then goes on from the poses worked out (a goal expansion's
  // piece is most often one segment); in a later one it works them out again.
  PoseTrig seg_start = from;
  const double rho = rs_.turning_radius();
  double driven_m = 0.0;
  for (int i = 0; i < path.segment_count; ++i) {
    const RsSegment& seg = path.segments[static_cast<std::size_t>(i)];
    const double len = std::abs(seg.length_m);
    if (first_m <= driven_m + len || i + 1 == path.segment_count) {
      const int n = poses_on(seg);
      const double steps = len > 0.0 ? (first_m - driven_m) / len * n : n;
      const int k = std::clamp(static_cast<int>(std::lround(steps)), 1, n);
      begin_segment(seg_start, seg, n, turn_of(seg));
      walk_to(k);
      const SweptPose& q = poses_[static_cast<std::size_t>(k)];
      if (!discs_clear(q) && !pose_free(q.pose, q.c, q.s)) return false;
      return !walk(from, path, i == 0);
    }
    driven_m += len;
    seg_start = PoseTrig(advance(seg_start, seg.kind, seg.length_m, rho));
  }
  return true;  // no segment: nothing to check, as first_contact finds
}

// advance()'s closed form, with the heading's cosine and sine rotated on by the
// same angle each step instead of recomputed (they drift by about 1e-16 a step, far
// inside the half-step margin), and shared with the footprint check. The poses are
// worked out as far as the walk asks (walk_to): a piece is often blocked early.
void MotionChecker::begin_segment(const PoseTrig& from, const RsSegment& seg, int n, double turn) {
  const double rho = rs_.turning_radius();
  walk_ = {from.pose, from.cos_heading, from.sin_heading, seg.length_m, turn, n};
  const double step_angle = turn * std::copysign(std::abs(seg.length_m) / n, seg.length_m) / rho;
  if (step_angle != step_angle_) {  // a search asks of the same few primitives again and again
    step_angle_ = step_angle;
    cos_step_ = std::cos(step_angle);
    sin_step_ = std::sin(step_angle);
    std::fill(growth_m_.begin(), growth_m_.end(), -1.0);  // run_growth_m's, for the old turn
  }
  // Grown, never shrunk: resizing down and up again wrote every pose of a long piece
  // (a sixth of the quality mode's time on a car park), most never walked to.
  if (poses_.size() < static_cast<std::size_t>(n) + 1) poses_.resize(static_cast<std::size_t>(n) + 1);
  poses_[0] = {from.pose, from.cos_heading, from.sin_heading};
  walked_ = 0;
}

void MotionChecker::walk_to(int k) {
  const double rho = rs_.turning_radius();
  const core::Pose& from = walk_.from;
  for (; walked_ < k; ++walked_) {
    const int j = walked_ + 1;
    const double u = std::copysign(std::abs(walk_.signed_len) * j / walk_.n, walk_.signed_len);
    const SweptPose& before = poses_[static_cast<std::size_t>(walked_)];
    SweptPose& q = poses_[static_cast<std::size_t>(j)];
    if (walk_.turn == 0.0) {
      q = {{from.x + u * walk_.c0, from.y + u * walk_.s0, from.heading}, walk_.c0, walk_.s0};
    } else {
      const double c = before.c * cos_step_ - before.s * sin_step_, s = before.s * cos_step_ + before.c * sin_step_;
      q = {{from.x + walk_.turn * rho * (s - walk_.s0), from.y - walk_.turn * rho * (c - walk_.c0),
            from.heading + walk_.turn * u / rho},
           c, s};
    }
  }
}

// The first pose of poses_[a..b] whose footprint touches something, or 0. A box
// that holds the footprints of a run and touches nothing clears the whole run;
// one that touches is split, the earlier half first, down to runs short enough to
// check pose by pose. The answer is the pose-by-pose one: a box only ever clears.
int MotionChecker::first_blocked(int a, int b) {
  if (b - a + 1 <= kHullLeaf) {
    for (int k = a; k <= b; ++k) {
      const SweptPose& q = poses_[static_cast<std::size_t>(k)];
      if (!pose_free(q.pose, q.c, q.s)) return k;
    }
    return 0;
  }
  if (!run_box_collides(a, b)) return 0;
  const int mid = a + (b - a) / 2;
  if (const int k = first_blocked(a, mid)) return k;
  return first_blocked(mid + 1, b);
}

// A box in the frame of the run's middle pose that holds every footprint of the
// run poses_[a..b]: each point of the car moves on an arc about the turning
// centre, which stays within its sagitta, r (1 - cos(turn / 2)), of the chord
// between its first and last places, and the chords lie in the hull of the first
// and last footprints. So the box of those two footprints' corners, grown by the
// largest corner's sagitta (0 on a straight), holds them all.
bool MotionChecker::run_box_collides(int a, int b) {
  ++collision_checks_;
  ++hull_checks_;
  const SweptPose& m = poses_[static_cast<std::size_t>(a + (b - a) / 2)];
  const core::FootprintBox& f = checker_.footprint();
  Eigen::Vector2d lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Eigen::Vector2d hi = -lo;
  for (const int k : {a, b}) {
    const SweptPose& q = poses_[static_cast<std::size_t>(k)];
    for (const double x : {f.x_min, f.x_max})
      for (const double y : {f.y_min, f.y_max}) {
        const double wx = q.pose.x + q.c * x - q.s * y - m.pose.x, wy = q.pose.y + q.s * x + q.c * y - m.pose.y;
        const Eigen::Vector2d local{m.c * wx + m.s * wy, -m.s * wx + m.c * wy};
        lo = lo.cwiseMin(local);
        hi = hi.cwiseMax(local);
      }
  }
  const double grow_m = run_growth_m(b - a);
  return checker_.box_collides(m.pose, m.c, m.s, lo - Eigen::Vector2d{grow_m, grow_m}, hi + Eigen::Vector2d{grow_m, grow_m});
}

// The largest corner's sagitta over a run of `steps` steps of the segment being
// walked (and the boxes' margin for rounding): a search asks of the same few runs
// on the same few primitives, so each length's is kept until the step's turn
// changes (begin_segment).
double MotionChecker::run_growth_m(int steps) {
  double& grow_m = growth_m_[static_cast<std::size_t>(steps)];
  if (grow_m < 0.0) {
    const double turn_rad = std::abs(step_angle_) * steps;
    grow_m = farthest_corner_from_centre_m_ * (1.0 - std::cos(0.5 * turn_rad)) + kHullRoundingM;
  }
  return grow_m;
}

}  // namespace parkstack::planner
