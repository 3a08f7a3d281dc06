#pragma once
// The car's range sensors simulated in the Box2D world: each beam a fan of
// ray casts from the car's true pose, hitting walls, parked cars and agents
// alike (so what stands behind a parked van is not seen), its echo the nearest
// hit, with noise, dropout and latency. Seeded apart from the pose noise, so
// a run's other random draws stay as they were.
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <vector>

#include "parkstack/core/random.hpp"
#include "parkstack/core/range_sensors.hpp"
#include "parkstack/sim/world.hpp"

namespace parkstack::sim {

/// One ray as cast, for drawing the beams (--show-sensors).
struct CastRay {
  Eigen::Vector2d from{0.0, 0.0}, to{0.0, 0.0};
  bool hit = false;
};

class SensorSimulator {
 public:
  /// `distinct_by_m`: how much shorter than the map's an echo must be to tell of
  /// something new (the perception's tolerance), for first_echo_s.
  SensorSimulator(const core::CarParams& car, const core::SensingParams& params, double dt_s, std::uint64_t seed,
                  double distinct_by_m);

  /// Step k of the simulation (time t, s), the car at its true pose: fires the
  /// sensors due and returns the echoes that reach the car at t.
  std::vector<core::RangeReturn> step(World& world, std::int64_t k, double t_s, const core::Pose& pose);
  const std::vector<core::RangeSensor>& sensors() const { return sensors_; }
  /// When an echo of agent i (its nearest hit in a beam, shorter than what the
  /// map alone would echo by distinct_by_m) first went out: the moment it
  /// appeared to the car (ground truth, for the verdict; the car is never told
  /// whose an echo is).
  std::optional<double> first_echo_s(std::size_t agent) const;
  /// Whether any sensor fires at step k.
  bool fires_at(std::int64_t k) const;
  /// The rays of the latest firing of each sensor.
  const std::vector<std::vector<CastRay>>& rays() const { return rays_; }

 private:
  struct InFlight {
    double arrives_s;
    core::RangeReturn echo;
  };
  core::RangeReturn fire(World& world, std::size_t i, double t_s, const core::Pose& pose);

  core::SensingParams params_;
  std::vector<core::RangeSensor> sensors_;
  std::int64_t ultrasonic_period_, lidar_period_;  // in steps
  core::Rng rng_;
  std::deque<InFlight> in_flight_;  // in order of arrival: every sensor of a kind has one latency
  std::vector<std::vector<CastRay>> rays_;
  double distinct_by_m_;
  std::map<std::size_t, double> first_echo_s_;  // by agent
};

}  // namespace parkstack::sim
