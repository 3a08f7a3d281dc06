#pragma once
// The closed loop: the tracker (controller/tracker.hpp) drives the kinematic
// car along a planned path through the Box2D world at a fixed step, replanning
// through a callback when it asks; every step goes into the trace. Contact
// ends the run.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "parkstack/controller/pure_pursuit.hpp"
#include "parkstack/controller/replanning.hpp"
#include "parkstack/controller/safety.hpp"
#include "parkstack/core/range_sensors.hpp"
#include "parkstack/core/path.hpp"
#include "parkstack/core/scenario.hpp"
#include "parkstack/core/trace.hpp"
#include "parkstack/sim/manoeuvre.hpp"
#include "parkstack/sim/sensors.hpp"

namespace parkstack::sim {

/// Off by default; seeded.
struct Imperfections {
  double position_noise_m = 0.0;    // std dev of the measured position
  double heading_noise_rad = 0.0;   // std dev of the measured heading
  double actuation_delay_s = 0.0;   // commands take effect this much later
  double speed_lag_s = 0.0;         // first-order time constant of speed tracking
  std::uint64_t seed = 1;
};

struct SimParams {
  double dt_s = 0.01;         // 100 Hz
  double time_limit_s = 0.0;  // 0: 30 s plus 4 s per metre of path plus 3 s per cusp
  Imperfections imperfections;
  // In a scenario with agents the car has sensors, and the safety layer acts on
  // what they see; without agents there is nothing to sense, and neither runs.
  core::SensingParams sensing;
  controller::SafetyParams safety;
  bool record_beams = false;  // keep every firing's rays (`run --show-sensors`): an output, not a setting
};

/// How the run went for one agent (core/agents.hpp).
struct AgentOutcome {
  std::string name;
  std::optional<double> start_s;     // when it started moving (none: its trigger never held in the run)
  std::optional<double> first_echo_s;  // when it first gave a sensor its echo: appeared to the car (none: never)
  double min_distance_m = 0.0;       // least distance from the ego's footprint (0 on contact); infinite if never present
  // Least time to collision: the distance over the speed at which it shrinks,
  // from step to step (none when it never shrank).
  std::optional<double> min_time_to_collision_s;
  bool contact = false;              // the run ended touching it
  std::optional<double> contact_speed_mps;  // the ego's speed then (0: it stood and the agent came into it)
};

struct Verdict {
  bool pass = false;
  std::vector<std::string> reasons;  // why it failed; empty on a pass
  double final_position_error_m = 0.0;
  double final_heading_error_rad = 0.0;
  double min_clearance_m = 0.0;
  int contacts = 0;  // steps in contact
  double duration_s = 0.0;
  int gear_changes = 0;
  double max_cross_track_m = 0.0;
  double distance_driven_m = 0.0;
  std::optional<double> contact_time_s;  // the first contact, which ended the run
  std::string contact_obstacle;          // its JSON pointer, e.g. /circles/0 ("" without contact)
  int replans = 0;                       // new paths driven
  std::vector<std::string> replan_log;   // one line per request: when, why, and what came of it
  ManoeuvreMetrics manoeuvre;            // how it drove: TPCAP's score, reverse, pace
  std::vector<AgentOutcome> agents;      // one per scenario agent, in order
  int safety_stops = 0;                  // times the safety layer held the car for something it saw
  int agent_replans = 0;                 // replans asked because something seen stood in the way
  double held_s = 0.0;                   // how long it held it, in all
};

/// A new path from a pose to the scenario's goal, or why there is none.
struct ReplanOutcome {
  std::optional<core::Path> path;
  std::string failure;
};
/// `seen`: what the car's sensors track, for the planner to keep clear of (empty without agents).
using Replanner = std::function<ReplanOutcome(const core::Pose& from, const core::Obstacles& seen)>;

/// Where an agent was at a trace row, and how near the ego.
struct AgentSample {
  core::Pose pose;
  bool present = true;
  double distance_m = 0.0;  // from the ego's footprint; 0 on contact; infinite when not present
};

/// What the safety layer saw at a trace row (a scenario with agents).
struct SensingSample {
  std::vector<Eigen::Vector2d> points;  // tracked, where the car believes them
  bool held = false;                    // the safety layer holds the car
};

/// The rays of a firing of the sensors, cast from the pose of trace row `row`.
struct BeamFiring {
  std::size_t row = 0;
  std::vector<CastRay> rays;
};

struct RunResult {
  core::Trace trace;
  std::vector<BeamFiring> beams;                    // with record_beams: every firing, in order
  std::vector<SensingSample> sensing;               // one per trace row (empty without agents)
  std::vector<std::vector<AgentSample>> agent_rows;  // one per trace row, one sample per agent (empty without agents)
  Verdict verdict;
  std::vector<Eigen::Vector2d> lookahead;  // one per trace row
  std::vector<core::Path> replanned;       // the paths driven after the first, in order
};

/// Without a replanner, a replan request is answered "drive on along the path".
RunResult run_closed_loop(const core::Scenario& scenario, const core::Path& path,
                          const controller::ControllerParams& controller, const SimParams& params,
                          const controller::ReplanParams& replan = {}, const Replanner& replanner = {});

/// The verdict of a trace against the scenario (pass iff no contact, within
/// the goal tolerance, stopped, and finished before the time limit). The
/// replans are the caller's to fill in. The first contact's obstacle is found from
/// the map, unless `contact_with` names what was touched (an agent); `contact_how`
/// is added to the contact's reason after its time (how an agent came into the car).
Verdict judge(const core::Scenario& scenario, const core::Trace& trace, bool finished, double time_limit_s,
              double max_cross_track_m, const std::string& contact_with = {}, const std::string& contact_how = {});

}  // namespace parkstack::sim
