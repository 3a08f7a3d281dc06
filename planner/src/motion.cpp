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
      straight_step_m_(sweep_step_m) {}

bool MotionChecker::piece_free(const core::Pose& start, const RsPath& path) {
  core::Pose seg_start = start;
  const double rho = rs_.turning_radius();
  for (int i = 0; i < path.segment_count; ++i) {
    const RsSegment& seg = path.segments[static_cast<std::size_t>(i)];
    const double len = std::abs(seg.length_m);
    const double step = seg.kind == RsSegment::Kind::straight ? straight_step_m_ : arc_step_m_;
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int k = 1; k <= n; ++k) {
      const double u = std::copysign(len * k / n, seg.length_m);
      if (!pose_free(advance(seg_start, seg.kind, u, rho))) return false;
    }
    seg_start = advance(seg_start, seg.kind, seg.length_m, rho);
  }
  return true;
}

}  // namespace parkstack::planner
