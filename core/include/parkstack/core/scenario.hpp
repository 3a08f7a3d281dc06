#pragma once
// A parking problem: the car, the search space, the obstacles, init and goal.
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "parkstack/core/agents.hpp"
#include "parkstack/core/car.hpp"
#include "parkstack/core/obstacles.hpp"
#include "parkstack/core/pose.hpp"

namespace parkstack::core {

struct GoalTolerance {
  double position_m = 0.10;
  double heading_rad = std::numbers::pi / 32.0;
};

struct Scenario {
  std::string name;
  CarParams car;
  Bounds bounds;
  Pose init;
  Pose goal;
  GoalTolerance goal_tolerance;
  Obstacles obstacles;
  std::vector<Agent> agents;  // they move; the planner never sees them (agents.hpp)
  std::optional<std::uint64_t> seed;
  /// Added to every coordinate on the way out: a scenario recentred on load
  /// (TPCAP cases near 1e9 m) is written back in the file's own coordinates.
  Eigen::Vector2d origin_offset{0.0, 0.0};
};

inline bool within_goal(const Scenario& s, const Pose& p) {
  return distance(p, s.goal) <= s.goal_tolerance.position_m &&
         heading_difference(p.heading, s.goal.heading) <= s.goal_tolerance.heading_rad;
}

}  // namespace parkstack::core
