#pragma once
// The closed loop: pure pursuit drives the kinematic car along a planned path
// through the Box2D world at a fixed step; every step goes into the trace.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "parkstack/controller/pure_pursuit.hpp"
#include "parkstack/core/path.hpp"
#include "parkstack/core/scenario.hpp"
#include "parkstack/core/trace.hpp"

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
  double time_limit_s = 0.0;  // 0: 30 s plus 4 s per metre of path at cruise speed 1 m/s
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
};

struct RunResult {
  core::Trace trace;
  Verdict verdict;
  std::vector<Eigen::Vector2d> lookahead;  // one per trace row
};

RunResult run_closed_loop(const core::Scenario& scenario, const core::Path& path,
                          const controller::ControllerParams& controller, const SimParams& params);

/// The verdict of a trace against the scenario (pass iff no contact, within
/// the goal tolerance, stopped, and finished before the time limit).
Verdict judge(const core::Scenario& scenario, const core::Trace& trace, bool finished, double time_limit_s,
              double max_cross_track_m);

}  // namespace parkstack::sim
