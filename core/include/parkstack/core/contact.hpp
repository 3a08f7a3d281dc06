#pragma once
// Which obstacle the car's footprint touches, and how deep: for messages a user
// can act on ("the goal overlaps /polygons/3 by 0.12 m"). CollisionChecker
// answers yes or no fast; this answers which and how much, slowly.
#include <optional>
#include <string>
#include <vector>

#include "parkstack/core/car.hpp"
#include "parkstack/core/obstacles.hpp"
#include "parkstack/core/pose.hpp"

namespace parkstack::core {

struct Contact {
  std::string obstacle;  // a JSON pointer into the scenario: /circles/2, /segments/0, /polygons/3, or /bounds
  double depth_m;        // penetration depth (0 when only touching); for /bounds, how far a corner is outside
};

/// Every obstacle the footprint (with the car's safety margin) touches or
/// overlaps at the pose, deepest first. The depth is the least translation that
/// separates the two (separating-axis test; a concave polygon's depth is that of
/// its deepest triangle). Agrees with CollisionChecker::collides on whether any
/// exists, up to rounding on touching contacts.
std::vector<Contact> contacts(const CarParams& car, const Bounds& bounds, const Obstacles& obstacles, const Pose& pose);

/// "/polygons/3 by 0.120 m": the deepest contact, for a message.
std::string describe(const Contact& contact);

}  // namespace parkstack::core
