#pragma once
// The Box2D world built from a scenario: obstacles as static shapes, the car
// footprint as a polygon on a kinematic body. Kinematic and static bodies never
// make contacts in Box2D 2.4.1, so contact and clearance are queried directly.
#include <memory>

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

  /// Moves the car body to the pose and measures contact and clearance.
  Probe probe(const core::Pose& pose);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace parkstack::sim
