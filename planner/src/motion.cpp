#include "parkstack/planner/motion.hpp"

#include <cmath>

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

MotionChecker::MotionChecker(const core::Scenario& s, double sweep_step_m, RsSolver solver)
    : rs_(s.car.min_turning_radius, solver),
      checker_(grown_by_half_step(s.car, sweep_step_m), s.bounds, s.obstacles),
      // On an arc of radius rho a corner at distance r from the axle moves at
      // most (1 + r / rho) times the axle's arc length.
      arc_step_m_(sweep_step_m / (1.0 + checker_.corner_radius() / s.car.min_turning_radius)),
      straight_step_m_(sweep_step_m) {
  const core::FootprintBox& b = checker_.footprint();
  disc_centre_ = {0.5 * (b.x_min + b.x_max), 0.5 * (b.y_min + b.y_max)};
  disc_radius_m_ = 0.5 * std::hypot(b.x_max - b.x_min, b.y_max - b.y_min);
  disc_speed_ = 1.0 + disc_centre_.norm() / s.car.min_turning_radius;
}

bool MotionChecker::piece_free(const core::Pose& start, const RsPath& path) {
  core::Pose seg_start = start;
  const double rho = rs_.turning_radius();
  // Along the piece the disc's centre moves at most disc_speed_ per metre, so its
  // clearance changes no faster: a clear disc (distance d > radius) stays clear
  // for (d - radius) / disc_speed_ metres, and a blocked one stays blocked for
  // (radius - d) / disc_speed_ metres, in which the disc is not asked again.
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
    const double c0 = std::cos(seg_start.heading), s0 = std::sin(seg_start.heading);
    const double turn = seg.kind == RsSegment::Kind::left ? 1.0 : seg.kind == RsSegment::Kind::right ? -1.0 : 0.0;
    const double step_u = std::copysign(len / n, seg.length_m), step_angle = turn * step_u / rho;
    const double cos_step = std::cos(step_angle), sin_step = std::sin(step_angle);
    double c = c0, s = s0;
    for (int k = 1; k <= n; ++k) {
      const double u = std::copysign(len * k / n, seg.length_m);
      core::Pose p;
      if (turn == 0.0) {
        p = {seg_start.x + u * c0, seg_start.y + u * s0, seg_start.heading};
      } else {
        const double c_next = c * cos_step - s * sin_step;
        s = s * cos_step + c * sin_step;
        c = c_next;
        p = {seg_start.x + turn * rho * (s - s0), seg_start.y - turn * rho * (c - c0), seg_start.heading + turn * u / rho};
      }
      const double at_m = driven_m + len * k / n;
      if (at_m <= clear_until_m) continue;
      if (at_m >= ask_disc_at_m) {
        const Eigen::Vector2d centre{p.x + c * disc_centre_.x() - s * disc_centre_.y(),
                                     p.y + s * disc_centre_.x() + c * disc_centre_.y()};
        const double margin_m = checker_.free_distance(centre) - disc_radius_m_;
        if (margin_m > kRoundingM) {
          clear_until_m = at_m + (margin_m - kRoundingM) / disc_speed_;
          continue;
        }
        ask_disc_at_m = at_m - margin_m / disc_speed_;
      }
      if (!pose_free(p, c, s)) return false;
    }
    driven_m += len;
    seg_start = advance(seg_start, seg.kind, seg.length_m, rho);
  }
  return true;
}

}  // namespace parkstack::planner
