#pragma once
// Delay compensation: a command takes effect `delay` after it is given, so the
// controller steers for the pose the car will have by then, the estimated pose
// driven on by the commands still in flight (a Smith predictor on the
// kinematic bicycle, with the known steering-rate limit and speed lag).
#include <cstddef>
#include <deque>

#include "parkstack/core/car.hpp"
#include "parkstack/core/kinematics.hpp"

namespace parkstack::controller {

using core::VehicleState;

class DelayCompensator {
 public:
  /// `delay_steps` control steps of dt pass between a command and its effect.
  DelayCompensator(std::size_t delay_steps, double dt_s, const core::CarParams& car, double max_steer_rate_radps,
                   double speed_lag_s = 0.0);

  /// The state in which a command given now will start to act.
  VehicleState predict(const VehicleState& now) const;
  /// Records the command just given.
  void issued(double speed_mps, double steer_rad);

 private:
  struct InFlight {
    double speed_mps, steer_rad;
  };
  std::size_t delay_steps_;
  double dt_s_;
  core::CarParams car_;
  double max_steer_rate_radps_;
  double speed_lag_s_;
  std::deque<InFlight> in_flight_;  // oldest first
};

}  // namespace parkstack::controller
