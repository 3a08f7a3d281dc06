#pragma once
// The Box2D world built from a scenario: obstacles as static shapes, the car
// footprint as a polygon on a kinematic body, each agent (core/agents.hpp) a
// kinematic body the closed loop moves every step. Kinematic and static bodies never
// make contacts in Box2D 2.4.1, so contact and clearance are queried directly.
#include <memory>
#include <optional>

#include <Eigen/Core>

#include "parkstack/core/scenario.hpp"

namespace parkstack::sim {

struct Probe {
  bool contact = false;    // the footprint touches or overlaps an obstacle
  double clearance_m = 0;  // distance to the nearest obstacle, 0 on contact
};

class World {
 public:
  explicit World(const core::Scenario& scenario);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Moves the car body to the pose and measures contact and clearance to the
  /// static obstacles (agents are apart: probe_agent).
  Probe probe(const core::Pose& pose);

  /// Moves agent i (scenario.agents[i]); one that is not present leaves the world.
  void place_agent(std::size_t i, const core::AgentState& state);
  /// Contact and distance of the car's footprint at the pose to agent i (none if it is not present).
  std::optional<Probe> probe_agent(std::size_t i, const core::Pose& pose);
  /// The first obstacle or present agent (not the car) on the ray from `from` at
  /// `angle_rad`, within `range_m`: its distance (m) and what was hit.
  struct RayHit {
    double distance_m = 0.0;
    std::optional<std::size_t> agent;  // the agent's index; none for a static obstacle
  };
  std::optional<RayHit> cast_ray(const Eigen::Vector2d& from, double angle_rad, double range_m) const;
  /// The same against the static obstacles alone: the map the car knows.
  std::optional<double> cast_map_ray(const Eigen::Vector2d& from, double angle_rad, double range_m) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace parkstack::sim
