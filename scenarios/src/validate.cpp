#include "parkstack/scenarios/validate.hpp"

#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "parkstack/core/collision.hpp"
#include "parkstack/core/contact.hpp"
#include "parkstack/core/error.hpp"
#include "parkstack/core/geometry.hpp"

namespace parkstack::scenarios {

namespace {

void check_pose(const core::Scenario& s, const core::Pose& pose, const std::string& where,
                const std::string& field) {
  for (const auto& c : core::footprint_corners(s.car, pose))
    if (!s.bounds.contains(c))
      throw core::InputError(where, field, "the car's footprint is not strictly inside the bounds");
  const core::CollisionChecker checker(s.car, s.bounds, s.obstacles);
  if (checker.collides(pose)) {
    const auto found = core::contacts(s.car, s.bounds, s.obstacles, pose);
    const std::string which = found.empty() ? "an obstacle" : core::describe(found.front());
    throw core::InputError(where, field, "the car's footprint touches or overlaps " + which);
  }
}

// An agent's outline about its centre as a footprint (a pedestrian's: the
// square about its circle, and a point for the distance that decides).
core::CarParams body_of(const core::Agent& a, bool point) {
  core::CarParams b;
  const double l = a.kind == core::AgentKind::pedestrian ? (point ? 1e-6 : 2.0 * a.radius_m) : a.length_m;
  const double w = a.kind == core::AgentKind::pedestrian ? l : a.width_m;
  b.length = l;
  b.width = w;
  b.rear_overhang = 0.5 * l;
  b.safety_margin = 0.0;
  return b;
}

// Where an agent starts it must be clear of the map: one inside a parked car
// would leave the parked car in the map when it drives off.
std::optional<std::string> obstacle_under(const core::Scenario& s, const core::Agent& a, const core::Pose& pose) {
  const bool pedestrian = a.kind == core::AgentKind::pedestrian;
  const double room = core::CollisionChecker(body_of(a, pedestrian), s.bounds, s.obstacles).clearance(pose);
  if (room > (pedestrian ? a.radius_m : 0.0)) return std::nullopt;
  for (const auto& c : core::contacts(body_of(a, false), s.bounds, s.obstacles, pose))
    if (c.obstacle != "/bounds") return core::describe(c);
  return "an obstacle";
}

}  // namespace

void validate(const core::Scenario& s, const std::string& where) {
  const auto& car = s.car;
  if (car.wheelbase + car.rear_overhang > car.length)
    throw core::InputError(where, "/car",
                           "wheelbase + rear_overhang must not exceed length (front overhang < 0)");
  if (car.safety_margin * 2.0 >= car.width)
    throw core::InputError(where, "/car/safety_margin", "must be less than half the car's width");

  const auto& b = s.bounds;
  if (!(b.x_max > b.x_min)) throw core::InputError(where, "/bounds/x_max", "must be greater than x_min");
  if (!(b.y_max > b.y_min)) throw core::InputError(where, "/bounds/y_max", "must be greater than y_min");
  if (b.width() > kMaxBoundsExtent || b.height() > kMaxBoundsExtent)
    throw core::InputError(where, "/bounds", "extent larger than 1e4 m");

  for (std::size_t i = 0; i < s.obstacles.segments.size(); ++i) {
    const auto& seg = s.obstacles.segments[i];
    if (seg.a == seg.b)
      throw core::InputError(where, "/segments/" + std::to_string(i), "has zero length");
  }
  for (std::size_t i = 0; i < s.obstacles.polygons.size(); ++i) {
    const auto& pts = s.obstacles.polygons[i].points;
    const std::string field = "/polygons/" + std::to_string(i) + "/points";
    if (pts.size() < 3) throw core::InputError(where, field, "needs at least 3 points");
    if (!core::polygon_is_simple(pts))
      throw core::InputError(where, field, "edges cross, repeat a vertex or fold back (not a simple polygon)");
    if (core::polygon_signed_area(pts) == 0.0) throw core::InputError(where, field, "has zero area");
  }

  const auto& tol = s.goal_tolerance;
  if (tol.heading_rad > std::numbers::pi)
    throw core::InputError(where, "/goal_tolerance/heading_rad", "must be at most pi");

  check_pose(s, s.init, where, "/init");
  check_pose(s, s.goal, where, "/goal");
  validate_agents(s, where);
}

void validate_agents(const core::Scenario& s, const std::string& where, std::size_t first) {
  for (std::size_t i = first; i < s.agents.size(); ++i) {
    const auto& a = s.agents[i];
    const std::string field = "/agents/" + std::to_string(i);
    for (std::size_t j = 0; j < i; ++j)
      if (s.agents[j].name == a.name)
        throw core::InputError(where, field + "/name", "\"" + a.name + "\" is the name of agent " + std::to_string(j) + " too");
    for (std::size_t k = 0; k < a.waypoints.size(); ++k)
      if (!s.bounds.contains(a.waypoints[k].position))
        throw core::InputError(where, field + "/waypoints/" + std::to_string(k), "lies outside the bounds");
    const core::AgentState start = core::agent_state(a, 0.0);
    const core::CollisionChecker checker(core::without_margin(s.car), s.bounds, core::agent_outline(a, start.pose));
    if (checker.collides(s.init))
      throw core::InputError(where, field, "stands where the ego car starts (its outline overlaps the car at /init)");
    if (const auto under = obstacle_under(s, a, start.pose))
      throw core::InputError(where, field + "/waypoints/0", "the agent's outline there overlaps " + *under);
  }
}

}  // namespace parkstack::scenarios
