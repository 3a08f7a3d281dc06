#include "parkstack/sim/sensors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace parkstack::sim {

namespace {
std::int64_t period_steps(double rate_hz, double dt_s) {
  return std::max<std::int64_t>(1, std::llround(1.0 / (rate_hz * dt_s)));
}
// A stream of its own: the pose noise's draws do not move when sensors are added.
constexpr std::uint64_t kSensorStream = 0x5e45u;
}  // namespace

SensorSimulator::SensorSimulator(const core::CarParams& car, const core::SensingParams& params, double dt_s,
                                 std::uint64_t seed, double distinct_by_m)
    : params_(params), sensors_(core::car_sensors(car, params)),
      ultrasonic_period_(period_steps(params.ultrasonic.rate_hz, dt_s)),
      lidar_period_(period_steps(params.lidar.rate_hz, dt_s)), rng_(seed ^ (kSensorStream << 32)),
      rays_(sensors_.size()), distinct_by_m_(distinct_by_m) {}

core::RangeReturn SensorSimulator::fire(World& world, std::size_t i, double t_s, const core::Pose& pose) {
  const core::RangeSensor& s = sensors_[i];
  const Eigen::Vector2d from = core::sensor_origin(s, pose);
  double nearest = std::numeric_limits<double>::infinity();
  std::optional<std::size_t> whose;  // the agent the nearest hit belongs to
  rays_[i].clear();
  for (int j = 0; j < s.rays; ++j) {
    const double angle = core::ray_angle(s, pose, j);
    const auto hit = world.cast_ray(from, angle, s.max_range_m);
    const double range = hit ? hit->distance_m : s.max_range_m;
    rays_[i].push_back({from, from + range * Eigen::Vector2d(std::cos(angle), std::sin(angle)), hit.has_value()});
    if (hit && hit->distance_m >= s.min_range_m && hit->distance_m < nearest) {
      nearest = hit->distance_m;
      whose = hit->agent;
    }
  }
  core::RangeReturn echo{i, t_s, std::nullopt};
  const double noise = s.ultrasonic ? params_.ultrasonic.noise_m : params_.lidar.noise_m;
  const double dropout = s.ultrasonic ? params_.ultrasonic.dropout : params_.lidar.dropout;
  // Both draws every firing, echo or not: the stream does not depend on what was hit.
  const double lost = rng_.uniform01(), error = rng_.normal();
  if (std::isfinite(nearest) && lost >= dropout) {
    echo.range_m = std::max(0.0, nearest + noise * error);
    if (whose && !first_echo_s_.contains(*whose)) {
      double map = std::numeric_limits<double>::infinity();  // what the map alone would echo
      for (int j = 0; j < s.rays; ++j)
        if (const auto wall = world.cast_map_ray(from, core::ray_angle(s, pose, j), s.max_range_m); wall && *wall >= s.min_range_m)
          map = std::min(map, *wall);
      if (nearest < map - distinct_by_m_) first_echo_s_.emplace(*whose, t_s);
    }
  }
  return echo;
}

std::optional<double> SensorSimulator::first_echo_s(std::size_t agent) const {
  const auto it = first_echo_s_.find(agent);
  return it == first_echo_s_.end() ? std::nullopt : std::optional<double>(it->second);
}

bool SensorSimulator::fires_at(std::int64_t k) const {
  for (const auto& s : sensors_)
    if (k % (s.ultrasonic ? ultrasonic_period_ : lidar_period_) == 0) return true;
  return false;
}

std::vector<core::RangeReturn> SensorSimulator::step(World& world, std::int64_t k, double t_s, const core::Pose& pose) {
  for (std::size_t i = 0; i < sensors_.size(); ++i) {
    const bool ultrasonic = sensors_[i].ultrasonic;
    if (k % (ultrasonic ? ultrasonic_period_ : lidar_period_) != 0) continue;
    const double latency = ultrasonic ? params_.ultrasonic.latency_s : params_.lidar.latency_s;
    const InFlight flight{t_s + latency, fire(world, i, t_s, pose)};
    // Kept in order of arrival (the two kinds have their own latencies).
    auto at = std::upper_bound(in_flight_.begin(), in_flight_.end(), flight.arrives_s,
                               [](double a, const InFlight& f) { return a < f.arrives_s; });
    in_flight_.insert(at, flight);
  }
  std::vector<core::RangeReturn> arrived;
  constexpr double kSlack_s = 1e-9;  // the step's time is k * dt, the arrival a sum: equal in effect
  while (!in_flight_.empty() && in_flight_.front().arrives_s <= t_s + kSlack_s) {
    arrived.push_back(in_flight_.front().echo);
    in_flight_.pop_front();
  }
  return arrived;
}

}  // namespace parkstack::sim
