#include "parkstack/controller/delay_compensator.hpp"

#include <algorithm>
#include <cmath>

#include "parkstack/core/kinematics.hpp"

namespace parkstack::controller {

DelayCompensator::DelayCompensator(std::size_t delay_steps, double dt_s, const core::CarParams& car,
                                   double max_steer_rate_radps, double speed_lag_s)
    : delay_steps_(delay_steps), dt_s_(dt_s), car_(car), max_steer_rate_radps_(max_steer_rate_radps),
      speed_lag_s_(speed_lag_s),
      in_flight_(delay_steps, InFlight{0.0, 0.0}) {}

VehicleState DelayCompensator::predict(const VehicleState& now) const {
  VehicleState s = now;
  const double max_steer = car_.max_steer_rad();
  const double max_change = max_steer_rate_radps_ * dt_s_;
  const double response = speed_lag_s_ > 0.0 ? 1.0 - std::exp(-dt_s_ / speed_lag_s_) : 1.0;
  for (const InFlight& c : in_flight_) {
    const double steer = s.steer_rad + std::clamp(std::clamp(c.steer_rad, -max_steer, max_steer) - s.steer_rad,
                                                  -max_change, max_change);
    const double speed = s.speed_mps + (c.speed_mps - s.speed_mps) * response;
    // Across a step the speed and wheel angle move from the old to the new value.
    const double mean_speed = 0.5 * (s.speed_mps + speed);
    const double mean_steer = 0.5 * (s.steer_rad + steer);
    s.pose = core::drive_arc(s.pose, mean_speed * dt_s_, core::steer_curvature(mean_steer, car_.wheelbase));
    s.speed_mps = speed;
    s.steer_rad = steer;
  }
  return s;
}

void DelayCompensator::issued(double speed_mps, double steer_rad) {
  if (delay_steps_ == 0) return;
  in_flight_.push_back({speed_mps, steer_rad});
  in_flight_.pop_front();
}

}  // namespace parkstack::controller
