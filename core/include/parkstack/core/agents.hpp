#pragma once
// People and vehicles that move through a scenario: pedestrians (circles),
// cyclists and cars (rectangles with a heading). Each walks or drives a
// polyline of waypoints at a speed per leg, waiting where told, and starts on a
// trigger, as OpenSCENARIO's start triggers do: at a time, when the ego car
// comes near a point, or when it engages a gear (Euro NCAP's backover case).
// The planner never sees them; the ego car only through its sensors.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "parkstack/core/obstacles.hpp"
#include "parkstack/core/pose.hpp"

namespace parkstack::core {

enum class AgentKind { pedestrian, cyclist, car };
std::string_view agent_kind_name(AgentKind kind);  // "pedestrian", "cyclist", "car"
std::optional<AgentKind> agent_kind_from_name(std::string_view name);

struct AgentWaypoint {
  Eigen::Vector2d position{0.0, 0.0};
  double speed_mps = 0.0;  // on the leg that ends here; the first point has none
  double wait_s = 0.0;     // stands this long here before the next leg (or before it leaves)
  bool reverse = false;    // the leg that ends here is driven backwards (a car backing out)
};

struct AgentTrigger {
  enum class Kind { time, ego_near, ego_gear };
  Kind kind = Kind::time;
  double time_s = 0.0;                  // time: from this simulation time
  Eigen::Vector2d point{0.0, 0.0};      // ego_near: once the ego's rear-axle centre is within distance_m of it
  double distance_m = 0.0;
  int gear = -1;                        // ego_gear: once the ego engages it (+1 forward, -1 reverse)
  double delay_s = 0.0;                 // the agent starts this long after the condition first holds
};

struct Agent {
  std::string name;
  AgentKind kind = AgentKind::pedestrian;
  double radius_m = 0.3;                // a pedestrian's
  double length_m = 0.0, width_m = 0.0; // a cyclist's or car's rectangle, centred on its position
  double heading_rad = 0.0;             // before its first leg
  std::vector<AgentWaypoint> waypoints; // the first is where it stands until it starts; at least one
  AgentTrigger trigger;
  bool leaves = false;                  // after its last waypoint it leaves the scene (else it stays there)
};

struct AgentState {
  Pose pose;              // its centre, heading along its body (backwards on a reverse leg)
  double speed_mps = 0.0; // along its path (m/s, never negative)
  bool present = true;    // false once it has left
};

/// Where the agent is `elapsed_s` after it started (before its start, negative: at its first waypoint).
AgentState agent_state(const Agent& agent, double elapsed_s);
/// How long after its start the agent reaches its last waypoint and has waited there.
double agent_duration_s(const Agent& agent);
/// Its outline at a pose, as an obstacle: a circle, or the rectangle as a polygon.
Obstacles agent_outline(const Agent& agent, const Pose& pose);
/// Radius of the circle about its centre that holds its outline.
double agent_bounding_radius(const Agent& agent);

/// Whether the trigger's condition holds for the ego at time t (s) at `ego` in `gear`.
bool trigger_holds(const AgentTrigger& trigger, double t_s, const Pose& ego, int gear);

}  // namespace parkstack::core
