#pragma once
// The kinematic bicycle model on the rear axle, integrated with RK4, and its
// actuators: a steering-rate limit and a first-order lag on speed.
#include "parkstack/core/car.hpp"
#include "parkstack/core/kinematics.hpp"

namespace parkstack::sim {

using CarState = core::VehicleState;

struct Actuators {
  double max_steer_rate_radps = 1.0;
  double speed_lag_s = 0.0;  // first-order time constant of speed tracking; 0 tracks at once
};

/// Advances the state by dt towards the commanded speed and steering angle.
CarState step(const CarState& state, double speed_cmd, double steer_cmd, const core::CarParams& car,
              const Actuators& actuators, double dt_s);

}  // namespace parkstack::sim
