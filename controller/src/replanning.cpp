#include "parkstack/controller/replanning.hpp"

#include <cstdio>

namespace parkstack::controller {

namespace {
std::string format(const char* fmt, double a, double b) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}
}  // namespace

std::optional<std::string> corridor_exit(const TrackingErrors& e, const ReplanParams& p) {
  if (e.cross_track_m > p.max_cross_track_m)
    return format("cross-track error %.3f m > %.3f m", e.cross_track_m, p.max_cross_track_m);
  if (e.heading_error_rad > p.max_heading_error_rad)
    return format("heading error %.3f rad > %.3f rad", e.heading_error_rad, p.max_heading_error_rad);
  if (e.clearance_m < p.min_clearance_m)
    return format("clearance %.3f m < %.3f m", e.clearance_m, p.min_clearance_m);
  return std::nullopt;
}

std::optional<std::string> missed_cusp(const core::Pose& estimate, const core::Pose& target, const ReplanParams& p) {
  const double d = core::distance(estimate, target);
  if (d > p.cusp_position_error_m) return format("stopped %.3f m from the cusp (> %.3f m)", d, p.cusp_position_error_m);
  const double h = core::heading_difference(estimate.heading, target.heading);
  if (h > p.cusp_heading_error_rad)
    return format("stopped %.3f rad off the cusp's heading (> %.3f rad)", h, p.cusp_heading_error_rad);
  return std::nullopt;
}

std::optional<std::string> missed_goal(const core::Pose& estimate, const core::Pose& goal,
                                       const core::GoalTolerance& tolerance, const ReplanParams& p) {
  const double d = core::distance(estimate, goal);
  const double d_max = p.goal_tolerance_fraction * tolerance.position_m;
  if (d > d_max) return format("stopped %.3f m from the goal (> %.3f m)", d, d_max);
  const double h = core::heading_difference(estimate.heading, goal.heading);
  const double h_max = p.goal_tolerance_fraction * tolerance.heading_rad;
  if (h > h_max) return format("stopped %.3f rad off the goal's heading (> %.3f rad)", h, h_max);
  return std::nullopt;
}

}  // namespace parkstack::controller
