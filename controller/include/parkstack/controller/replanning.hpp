#pragma once
// When the tracker gives up on its path and asks for a new one from where the
// car is: small pure functions of the tracking errors, as Nav2's regulated pure
// pursuit keeps its speed limits.
#include <optional>
#include <string>

#include "parkstack/core/pose.hpp"
#include "parkstack/core/scenario.hpp"

namespace parkstack::controller {

/// Defaults: a corridor well outside what a perfect car's tracking error reaches
/// (about 2 cm, docs/closed_loop.md), inside what the tracking margins absorb.
struct ReplanParams {
  bool enabled = true;
  double max_cross_track_m = 0.12;       // corridor half-width around the path
  double max_heading_error_rad = 0.15;   // heading off the path's beyond this
  double min_clearance_m = 0.02;         // the footprint, where braking now would stop it, this close to an obstacle
  double cusp_position_error_m = 0.08;   // stopped at a cusp further than this from it
  double cusp_heading_error_rad = 0.08;
  double goal_tolerance_fraction = 0.6;  // stopped at the goal outside this share of its tolerance
  double max_replans = 5;                // a whole number: at most this many per run
};

/// The errors of the estimated pose, as the tracker sees them.
struct TrackingErrors {
  double cross_track_m = 0.0;
  double heading_error_rad = 0.0;
  double clearance_m = 0.0;  // of the footprint, the least of now, after the delay, and after braking from there
};

/// While driving: a reason to stop and replan, or none.
std::optional<std::string> corridor_exit(const TrackingErrors& errors, const ReplanParams& params);

/// Stopped at a cusp (`target` is the cusp's pose): a reason to replan, or none.
std::optional<std::string> missed_cusp(const core::Pose& estimate, const core::Pose& target, const ReplanParams& params);

/// Stopped at the end of the path: a reason to replan towards the goal, or none.
std::optional<std::string> missed_goal(const core::Pose& estimate, const core::Pose& goal,
                                       const core::GoalTolerance& tolerance, const ReplanParams& params);

}  // namespace parkstack::controller
