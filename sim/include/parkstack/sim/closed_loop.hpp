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
#include "parkstack/core/path.hpp"
#include "parkstack/core/scenario.hpp"
#include "parkstack/core/trace.hpp"
#include "parkstack/sim/manoeuvre.hpp"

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
};

/// A new path from a pose to the scenario's goal, or why there is none.
struct ReplanOutcome {
  std::optional<core::Path> path;
  std::string failure;
};
using Replanner = std::function<ReplanOutcome(const core::Pose& from)>;

struct RunResult {
  core::Trace trace;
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
/// contact's obstacle and the replans are the caller's to fill in.
Verdict judge(const core::Scenario& scenario, const core::Trace& trace, bool finished, double time_limit_s,
              double max_cross_track_m);

}  // namespace parkstack::sim
