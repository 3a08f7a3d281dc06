#pragma once
// A drivable path: poses sampled along it, each with its direction of travel.
#include <vector>

#include "parkstack/core/pose.hpp"

namespace parkstack::core {

enum class Direction : int { reverse = -1, forward = 1 };

struct PathPoint {
  Pose pose;
  Direction direction = Direction::forward;
  double curvature = 0.0;  // 1/m, signed, positive turns left
};

struct Path {
  std::vector<PathPoint> points;

  bool empty() const { return points.empty(); }
  /// Arc length along the sampled points (m).
  double length() const;
  /// Number of changes of direction.
  int cusp_count() const;
  std::vector<Pose> poses() const;
};

}  // namespace parkstack::core
