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

MotionChecker::MotionChecker(const core::Scenario& s, double sweep_step_m, RsSolver solver, int cover_discs)
    : rs_(s.car.min_turning_radius, solver),
      checker_(grown_by_half_step(s.car, sweep_step_m), s.bounds, s.obstacles),
      // On an arc of radius rho a corner at distance r from the axle moves at
      // most (1 + r / rho) times the axle's arc length.
      arc_step_m_(sweep_step_m / (1.0 + checker_.corner_radius() / s.car.min_turning_radius)),
      straight_step_m_(sweep_step_m) {
  // The footprint cut into cover_discs equal lengths, each covered by the disc about it.
  const core::FootprintBox& b = checker_.footprint();
  const int n = std::max(1, cover_discs);
  const double part_m = (b.x_max - b.x_min) / n;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d centre{b.x_min + (i + 0.5) * part_m, 0.5 * (b.y_min + b.y_max)};
    discs_.push_back({centre, 0.5 * std::hypot(part_m, b.y_max - b.y_min), 1.0 + centre.norm() / s.car.min_turning_radius});
  }
  clearance_ = std::make_unique<detail::ClearanceCache>(checker_, s.bounds);
}

MotionChecker::~MotionChecker() = default;

std::optional<MotionChecker::Contact> MotionChecker::first_contact(const PoseTrig& start, const RsPath& path) {
  PoseTrig seg_start = start;
  const double rho = rs_.turning_radius();
  // Along the piece a disc's centre moves at most its speed per metre, so its
  // clearance changes no faster: a clear disc (distance d > radius) stays clear
  // for (d - radius) / speed metres, and a blocked one stays blocked for
  // (radius - d) / speed metres, in which the discs are not asked again. A pose
  // whose discs are all clear is free.
  constexpr double kRoundingM = 1e-9;  // far above the poses' rounding, far below the step
  double driven_m = 0.0;               // before the current segment
  double clear_until_m = -1.0;         // every pose up to here has a clear disc
  double ask_disc_at_m = 0.0;          // no clear disc before here
  for (int i = 0; i < path.segment_count; ++i) {
    const RsSegment& seg = path.segments[static_cast<std::size_t>(i)];
    const double len = std::abs(seg.length_m);
    const double step = seg.kind == RsSegment::Kind::straight ? straight_step_m_ : arc_step_m_;
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    // advance()'s closed form, with the heading's cosine and sine rotated on by
    // the same angle each step instead of recomputed (they drift by about 1e-16
    // a step, far inside the half-step margin), and shared with the footprint check.
    const core::Pose& from = seg_start.pose;
    const double c0 = seg_start.cos_heading, s0 = seg_start.sin_heading;
    const double turn = seg.kind == RsSegment::Kind::left ? 1.0 : seg.kind == RsSegment::Kind::right ? -1.0 : 0.0;
    const double step_u = std::copysign(len / n, seg.length_m), step_angle = turn * step_u / rho;
    if (step_angle != step_angle_) {  // a search asks of the same few primitives again and again
      step_angle_ = step_angle;
      cos_step_ = std::cos(step_angle);
      sin_step_ = std::sin(step_angle);
    }
    const double cos_step = cos_step_, sin_step = sin_step_;
    double c = c0, s = s0;
    for (int k = 1; k <= n; ++k) {
      const double u = std::copysign(len * k / n, seg.length_m);
      core::Pose p;
      if (turn == 0.0) {
        p = {from.x + u * c0, from.y + u * s0, from.heading};
      } else {
        const double c_next = c * cos_step - s * sin_step;
        s = s * cos_step + c * sin_step;
        c = c_next;
        p = {from.x + turn * rho * (s - s0), from.y - turn * rho * (c - c0), from.heading + turn * u / rho};
      }
      const double at_m = driven_m + len * k / n;
      if (at_m <= clear_until_m) continue;
      if (at_m >= ask_disc_at_m) {
        double clear_for_m = std::numeric_limits<double>::infinity();
        for (const Disc& d : discs_) {
          const Eigen::Vector2d centre{p.x + c * d.centre.x() - s * d.centre.y(), p.y + s * d.centre.x() + c * d.centre.y()};
          const double margin_m = clearance_->lower_bound(centre) - d.radius_m;
          if (margin_m <= kRoundingM) {
            ask_disc_at_m = at_m - margin_m / d.speed;  // this disc is blocked until then
            clear_for_m = -1.0;
            break;
          }
          clear_for_m = std::min(clear_for_m, (margin_m - kRoundingM) / d.speed);
        }
        if (clear_for_m >= 0.0) {
          clear_until_m = at_m + clear_for_m;
          continue;
        }
      }
      if (!pose_free(p, c, s)) return Contact{driven_m + len * (k - 1) / n, at_m};  // and the pose before
    }
    driven_m += len;
    if (i + 1 < path.segment_count) seg_start = PoseTrig(advance(seg_start, seg.kind, seg.length_m, rho));
  }
  return std::nullopt;
}

}  // namespace parkstack::planner
