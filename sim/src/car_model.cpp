#include "parkstack/sim/car_model.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace parkstack::sim {

namespace {
// d/dt (x, y, heading) of the rear axle at speed v and steering angle delta.
Eigen::Vector3d derivative(const Eigen::Vector3d& q, double v, double delta, double wheelbase) {
  return {v * std::cos(q.z()), v * std::sin(q.z()), v * std::tan(delta) / wheelbase};
}
}  // namespace

CarState step(const CarState& s, double speed_cmd, double steer_cmd, const core::CarParams& car,
              const Actuators& act, double dt_s) {
  CarState next = s;
  const double max_steer = car.max_steer_rad();
  const double steer_target = std::clamp(steer_cmd, -max_steer, max_steer);
  const double max_change = act.max_steer_rate_radps * dt_s;
  next.steer_rad = s.steer_rad + std::clamp(steer_target - s.steer_rad, -max_change, max_change);
  next.speed_mps = act.speed_lag_s > 0.0 ? s.speed_mps + (speed_cmd - s.speed_mps) * (1.0 - std::exp(-dt_s / act.speed_lag_s))
                                         : speed_cmd;
  // RK4 over the step with the speed and steering varying linearly across it.
  const Eigen::Vector3d q(s.pose.x, s.pose.y, s.pose.heading);
  auto v_at = [&](double f) { return s.speed_mps + f * (next.speed_mps - s.speed_mps); };
  auto d_at = [&](double f) { return s.steer_rad + f * (next.steer_rad - s.steer_rad); };
  const Eigen::Vector3d k1 = derivative(q, v_at(0.0), d_at(0.0), car.wheelbase);
  const Eigen::Vector3d k2 = derivative(q + 0.5 * dt_s * k1, v_at(0.5), d_at(0.5), car.wheelbase);
  const Eigen::Vector3d k3 = derivative(q + 0.5 * dt_s * k2, v_at(0.5), d_at(0.5), car.wheelbase);
  const Eigen::Vector3d k4 = derivative(q + dt_s * k3, v_at(1.0), d_at(1.0), car.wheelbase);
  const Eigen::Vector3d r = q + dt_s / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  next.pose = {r.x(), r.y(), core::normalize_angle(r.z())};
  return next;
}

}  // namespace parkstack::sim
