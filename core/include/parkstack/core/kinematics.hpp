#pragma once
// The kinematic bicycle on the rear axle, driven exactly along its arc: what the
// controller's own models (odometry, delay prediction) integrate with. The
// simulator integrates the same model with its actuators (sim/car_model.hpp).
#include <cmath>

#include "parkstack/core/pose.hpp"

namespace parkstack::core {

/// The car as the bicycle model sees it: the simulator's state, and the
/// controller's estimate and prediction of it.
struct VehicleState {
  Pose pose;
  double speed_mps = 0.0;  // signed: negative in reverse
  double steer_rad = 0.0;  // front-wheel angle
};

/// The pose after driving `distance_m` (signed: negative in reverse) on a
/// constant curvature (1/m, positive to the left).
inline Pose drive_arc(const Pose& p, double distance_m, double curvature) {
  const double turn = curvature * distance_m;
  if (std::abs(turn) < 1e-9) {
    return {p.x + distance_m * std::cos(p.heading), p.y + distance_m * std::sin(p.heading), p.heading};
  }
  const double h = p.heading + turn;
  return {p.x + (std::sin(h) - std::sin(p.heading)) / curvature, p.y + (std::cos(p.heading) - std::cos(h)) / curvature,
          normalize_angle(h)};
}

/// The curvature of the bicycle at front-wheel angle `steer_rad`.
inline double steer_curvature(double steer_rad, double wheelbase_m) { return std::tan(steer_rad) / wheelbase_m; }

}  // namespace parkstack::core
